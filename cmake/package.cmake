# The installed CMake package: find_package(marsupial CONFIG REQUIRED) and marsupial::<module>.
include(CMakePackageConfigHelpers)

set(MARSUPIAL_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/marsupial)
install(EXPORT marsupialTargets NAMESPACE marsupial:: DESTINATION ${MARSUPIAL_CMAKE_INSTALL_DIR}
        COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/marsupialConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/marsupialConfig.cmake
                              INSTALL_DESTINATION ${MARSUPIAL_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/marsupialConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/marsupialConfig.cmake
              ${PROJECT_BINARY_DIR}/marsupialConfigVersion.cmake
        DESTINATION ${MARSUPIAL_CMAKE_INSTALL_DIR} COMPONENT development)
install(TARGETS marsupial RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
