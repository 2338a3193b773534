cmake_minimum_required(VERSION 3.16)
# C is needed: ParaView's package configuration probes MPI and HDF5 for C.
project(PolySmooth VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
include(GNUInstallDirs)
include(CTest)
# Executables in <build>/bin (the polysmooth command, test drivers), libraries in <build>/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed executables find the installed library wherever the prefix is.
if (NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif ()

option(POLYSMOOTH_USE_PARAVIEW "Build against ParaView (and its bundled VTK) when it is found" ON)

# ParaView first (its VTK and the plugin); a plain VTK >= 9.1 otherwise.
set(POLYSMOOTH_HAS_PARAVIEW OFF)
if (POLYSMOOTH_USE_PARAVIEW)
  find_package(ParaView QUIET)
  if (ParaView_FOUND)
    set(POLYSMOOTH_HAS_PARAVIEW ON)
  endif ()
endif ()
if (NOT POLYSMOOTH_HAS_PARAVIEW)
  find_package(VTK 9.1 REQUIRED)
  message(STATUS "PolySmooth: building against plain VTK ${VTK_VERSION} (no ParaView plugin)")
else ()
  message(STATUS "PolySmooth: building against ParaView ${ParaView_VERSION}")
endif ()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Real meshes shared by the workplace (never copied into the repository), and where failing
# image tests leave what they rendered.
get_filename_component(_polysmooth_shared "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(POLYSMOOTH_SHARED_DATA_DIR "${_polysmooth_shared}" CACHE PATH "Folder of the shared real meshes")
set(POLYSMOOTH_TEST_OUTPUT_DIR "${PROJECT_BINARY_DIR}/Testing/Temporary" CACHE PATH
  "Where tests write what they produce (images of failing image tests among it)")
file(MAKE_DIRECTORY "${POLYSMOOTH_TEST_OUTPUT_DIR}")
# Debian's interpreter is the one that sees Debian's vtkmodules (a pyenv python3 on PATH does not).
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif ()
find_package(Python3 COMPONENTS Interpreter Development)
# POLYSMOOTH_SANITIZE (ASan + UBSan on the project's targets): before any target is made.
include(cmake/PolySmoothSanitize.cmake)

set(POLYSMOOTH_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
  "Install directory of the polysmooth Python package, relative to the prefix")

# The VTK module: the same code whether VTK came with ParaView or alone.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES   PolySmooth::Filters
  PROVIDES_MODULES  polysmooth_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

vtk_module_build(
  MODULES               ${polysmooth_modules}
  INSTALL_EXPORT        PolySmooth
  ARCHIVE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION   "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION   "${CMAKE_INSTALL_INCLUDEDIR}/polysmooth"
  CMAKE_DESTINATION     "${CMAKE_INSTALL_LIBDIR}/cmake/PolySmooth"
  VERSION               "${PROJECT_VERSION}"
  TEST_DIRECTORY_NAME   "Testing")
add_subdirectory(Data)

# Python: `import polysmooth` (a package around the wrapped module).
if (Python3_FOUND)
  vtk_module_wrap_python(
    MODULES             ${polysmooth_modules}
    TARGET              PolySmooth::Python
    WRAPPED_MODULES     polysmooth_wrapped_modules
    PYTHON_PACKAGE      "polysmooth"
    MODULE_DESTINATION  "${POLYSMOOTH_PYTHON_DIR}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PolySmooth"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_EXPORT      PolySmoothPython
    BUILD_STATIC        OFF
    INSTALL_HEADERS     OFF)
  add_subdirectory(Python)
endif ()

add_subdirectory(Utilities/ExpatReparseFix)
add_subdirectory(Benchmarks)
if (NOT POLYSMOOTH_SANITIZE) # a program, not a test: not needed by the sanitizer job
  add_subdirectory(QualityBenchmark)
endif ()
add_subdirectory(Applications)
include(cmake/PolySmoothPackage.cmake)
if (POLYSMOOTH_HAS_PARAVIEW)
  add_subdirectory(Plugin)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
