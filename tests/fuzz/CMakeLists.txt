# libFuzzer targets (configure with -DWHET_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; see
# docs/hardening.md and scripts/fuzz.sh). Each fuzz_NAME.cpp is one target fuzz_NAME;
# the libraries are built with -fsanitize=fuzzer-no-link,address,undefined (see
# cmake/whet_target_options.cmake) and each target links the libFuzzer driver.
add_library(whet_fuzz_support STATIC fuzz_support.cpp fuzz_targets.cpp)
target_link_libraries(whet_fuzz_support PUBLIC whet::io whet::recover)
whet_target_options(whet_fuzz_support)

file(GLOB WHET_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
list(REMOVE_ITEM WHET_FUZZ_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_support.cpp
                                      ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_targets.cpp)
foreach(src ${WHET_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE whet_fuzz_support)
  whet_target_options(${name})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
