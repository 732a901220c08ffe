# A downstream project that uses the installed whetstone package:
#   cmake -S examples/cae_postprocess -B build-example -DCMAKE_PREFIX_PATH=/path/to/prefix
#   cmake --build build-example && build-example/cae_postprocess density.vtk part.stl
cmake_minimum_required(VERSION 3.20)
project(cae_postprocess LANGUAGES CXX)

find_package(whetstone 0.1 REQUIRED)

add_executable(cae_postprocess main.cpp)
target_link_libraries(cae_postprocess PRIVATE whet::io whet::recover)
target_compile_features(cae_postprocess PRIVATE cxx_std_20)
