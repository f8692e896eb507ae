# Exported CMake package: find_package(gazelight) gives gazelight::raster, gazelight::lighting, ...
include(CMakePackageConfigHelpers)
set(GAZELIGHT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gazelight)
install(EXPORT gazelightTargets NAMESPACE gazelight:: DESTINATION ${GAZELIGHT_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(cmake/gazelightConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gazelightConfig.cmake INSTALL_DESTINATION ${GAZELIGHT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gazelightConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gazelightConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/gazelightConfigVersion.cmake
        DESTINATION ${GAZELIGHT_CMAKE_DIR} COMPONENT dev)
