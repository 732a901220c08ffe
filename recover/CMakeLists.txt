# whet::recover — sources are every .cpp in this folder (one purpose per file; see docs/decisions.md).
file(GLOB WHET_RECOVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(whet_recover ${WHET_RECOVER_SOURCES})
add_library(whet::recover ALIAS whet_recover)
set_target_properties(whet_recover PROPERTIES EXPORT_NAME recover POSITION_INDEPENDENT_CODE ON)
target_include_directories(whet_recover PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:include/whetstone>)
whet_target_options(whet_recover)
target_link_libraries(whet_recover PUBLIC whet_kernel)
