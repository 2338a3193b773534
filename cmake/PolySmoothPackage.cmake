# The CMake package an application finds with find_package(PolySmooth): it brings
# PolySmooth::Filters and the VTK (or ParaView) it was built against.
include(CMakePackageConfigHelpers)
set(POLYSMOOTH_INSTALL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/PolySmooth")
if (POLYSMOOTH_HAS_PARAVIEW)
  set(POLYSMOOTH_DEPENDENCY "ParaView")
  set(POLYSMOOTH_DEPENDENCY_DIR "${ParaView_DIR}")
else ()
  set(POLYSMOOTH_DEPENDENCY "VTK")
  set(POLYSMOOTH_DEPENDENCY_DIR "${VTK_DIR}")
endif ()
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/PolySmoothConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/PolySmoothConfig.cmake"
  INSTALL_DESTINATION "${POLYSMOOTH_INSTALL_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/PolySmoothConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/PolySmoothConfig.cmake"
  "${CMAKE_BINARY_DIR}/PolySmoothConfigVersion.cmake"
  DESTINATION "${POLYSMOOTH_INSTALL_CMAKE_DIR}")
