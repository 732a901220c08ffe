cmake_minimum_required(VERSION 3.20)
project(whetstone VERSION 0.1.0 LANGUAGES CXX)

# Project-wide settings that apply to our targets only (never global CMAKE_CXX_FLAGS).
option(WHET_BUILD_TESTS "Build the doctest suite" ON)
option(WHET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WHET_TSAN "Build with ThreadSanitizer" OFF)
option(WHET_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Parallel loops (kernel/parallel.h); Debian's libtbb-dev.
find_package(TBB REQUIRED)

include(cmake/whet_target_options.cmake)

add_subdirectory(kernel)
add_subdirectory(io)
add_subdirectory(recover)
add_subdirectory(apps/whet)
add_subdirectory(bench)

if(WHET_BUILD_TESTS)
  find_package(doctest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(WHET_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/whet_install.cmake)
