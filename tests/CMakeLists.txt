# One doctest executable; every TEST_CASE becomes a CTest test (doctest_discover_tests).
file(GLOB WHET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(whet_tests ${WHET_TEST_SOURCES})
target_link_libraries(whet_tests PRIVATE whet::io whet::recover doctest::doctest)
target_compile_definitions(whet_tests PRIVATE
    WHET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WHET_BINARY_PATH="$<TARGET_FILE:whet>")
add_dependencies(whet_tests whet)
whet_target_options(whet_tests)
include(doctest)
doctest_discover_tests(whet_tests)

# The downstream example built against an installed tree (find_package(whetstone)).
add_test(NAME package.install_example
         COMMAND sh ${PROJECT_SOURCE_DIR}/tests/package/test_install.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(package.install_example PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
