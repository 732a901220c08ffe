# whet::kernel — sources are every .cpp in this folder (one purpose per file; see docs/decisions.md).
file(GLOB WHET_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(whet_kernel ${WHET_KERNEL_SOURCES})
add_library(whet::kernel ALIAS whet_kernel)
set_target_properties(whet_kernel PROPERTIES EXPORT_NAME kernel POSITION_INDEPENDENT_CODE ON)
target_include_directories(whet_kernel PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:include/whetstone>)
whet_target_options(whet_kernel)
target_link_libraries(whet_kernel PUBLIC Eigen3::Eigen Threads::Threads TBB::tbb)
