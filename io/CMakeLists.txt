# whet::io — sources are every .cpp in this folder (one purpose per file; see docs/decisions.md).
file(GLOB WHET_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(whet_io ${WHET_IO_SOURCES})
add_library(whet::io ALIAS whet_io)
set_target_properties(whet_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
target_include_directories(whet_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:include/whetstone>)
whet_target_options(whet_io)
# whet_recover for RecoverOptions and its option table only (the batch format's recover
# section and io/recover_options_json.h, from recover/recover_option_table.h); io runs no
# recovering itself (cmd_batch.cpp adds that step). No cycle: recover links only kernel.
target_link_libraries(whet_io PUBLIC whet_kernel whet_recover nlohmann_json::nlohmann_json
                              PRIVATE tinyobjloader::tinyobjloader_double)
