# Installs the layer libraries as a CMake package: find_package(terranav) -> terranav::<layer>.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_layers GLOBAL PROPERTY TERRANAV_LAYER_TARGETS)
install(TARGETS ${_layers} EXPORT terranavTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION include)
set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/terranav)
install(EXPORT terranavTargets NAMESPACE terranav:: DESTINATION ${_cmake_dir})
configure_package_config_file(cmake/terranavConfig.cmake.in
  "${PROJECT_BINARY_DIR}/terranavConfig.cmake" INSTALL_DESTINATION ${_cmake_dir})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/terranavConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/terranavConfig.cmake"
              "${PROJECT_BINARY_DIR}/terranavConfigVersion.cmake"
              cmake/TerranavDependencies.cmake
        DESTINATION ${_cmake_dir})
