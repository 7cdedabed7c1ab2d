# make install (README, "Installing"): the command line, the library with its public headers
# and a CMake package (find_package(stsopt) -> stsopt::stsopt), and the Python module.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS stsopt_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS stsopt EXPORT stsoptTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/stsopt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(STSOPT_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stsopt)
install(EXPORT stsoptTargets NAMESPACE stsopt:: DESTINATION ${STSOPT_PACKAGE_DIR})
configure_package_config_file(cmake/stsoptConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/stsoptConfig.cmake
                              INSTALL_DESTINATION ${STSOPT_PACKAGE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/stsoptConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/stsoptConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/stsoptConfigVersion.cmake
        DESTINATION ${STSOPT_PACKAGE_DIR})
if(TARGET stsopt_python)
  # Debian's python3 looks in <prefix>/lib/python3/dist-packages for /usr/local and /usr.
  install(TARGETS stsopt_python LIBRARY DESTINATION lib/python3/dist-packages)
endif()
