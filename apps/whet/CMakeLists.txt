# The whet command: one cmd_*.cpp per subcommand, main.cpp registers them.
file(GLOB WHET_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(whet ${WHET_APP_SOURCES})
target_link_libraries(whet PRIVATE whet::io whet::recover CLI11::CLI11)
target_compile_definitions(whet PRIVATE WHET_VERSION="${PROJECT_VERSION}")
whet_target_options(whet)
