# Installs the CMake package so that other projects can
#   find_package(cdsp 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE cdsp::cdsp)
include(CMakePackageConfigHelpers)
set(CDSP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cdsp)

install(EXPORT cdspTargets NAMESPACE cdsp:: DESTINATION ${CDSP_CMAKE_DIR})
configure_package_config_file(cmake/cdspConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cdspConfig.cmake
  INSTALL_DESTINATION ${CDSP_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cdspConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/cdspConfig.cmake
  ${PROJECT_BINARY_DIR}/cdspConfigVersion.cmake
  cmake/FindOpenBLAS.cmake cmake/FindMETIS.cmake cmake/FindCHOLMOD.cmake
  cmake/FindOSMesa.cmake cmake/CdspFindLibrary.cmake
  DESTINATION ${CDSP_CMAKE_DIR})
