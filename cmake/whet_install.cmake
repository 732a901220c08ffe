# Install rules and the CMake package so that find_package(whetstone) works downstream.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS whet_kernel whet_io whet_recover EXPORT whetstoneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/whetstone)
install(TARGETS whet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir kernel io recover)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/whetstone/${dir}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT whetstoneTargets NAMESPACE whet::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/whetstone)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/whetstoneConfig.cmake.in
        ${PROJECT_BINARY_DIR}/whetstoneConfig.cmake
        INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/whetstone)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/whetstoneConfigVersion.cmake
        COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/whetstoneConfig.cmake
              ${PROJECT_BINARY_DIR}/whetstoneConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/whetstone)
