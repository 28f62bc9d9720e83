# Installs a CMake package so that an out-of-tree research package can
#   find_package(Nami REQUIRED)
#   target_link_libraries(my_scheme PRIVATE Nami::core Nami::neighbors)
include(CMakePackageConfigHelpers)
install(TARGETS nami_trilinos nami_metis EXPORT NamiTargets)
install(EXPORT NamiTargets NAMESPACE Nami:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Nami)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/NamiConfig.cmake.in
  ${PROJECT_BINARY_DIR}/NamiConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Nami)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/NamiConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/NamiConfig.cmake ${PROJECT_BINARY_DIR}/NamiConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Nami)
