# The `polysmooth` command (see README.md here). It links the project's PolySmooth::Filters, so
# it runs from the build tree (<build>/bin/polysmooth) and is installed to <prefix>/bin with the
# sample it smooths without arguments in <prefix>/share/polysmooth.

# The same list whether VTK came with ParaView or alone; components already found are free.
set(_polysmooth_cli_components
  CommonCore
  CommonDataModel
  CommonExecutionModel
  FiltersGeometry
  IOCore
  IOGeometry
  IOImage
  IOLegacy
  IOPLY
  IOXML
  ChartsCore
  InteractionStyle
  RenderingAnnotation
  RenderingContext2D
  RenderingContextOpenGL2
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2
  ViewsContext2D)
find_package(VTK REQUIRED COMPONENTS ${_polysmooth_cli_components})
find_package(X11 QUIET) # to tell "no X display" from a crash when the report renders

add_executable(polysmooth
  polysmooth.cxx
  CommandLine.cxx
  CommandLine.h
  Console.cxx
  Console.h
  DisplayCheck.cxx
  MeshIO.cxx
  MeshIO.h
  MeshReaders.cxx
  MeshReaders.h
  OutputFile.cxx
  OutputFile.h
  Report.cxx
  Report.h)
list(TRANSFORM _polysmooth_cli_components PREPEND "VTK::" OUTPUT_VARIABLE _polysmooth_cli_targets)
# PolySmoothExpatFix first: as a direct dependency of the executable its XML_ParserCreate comes
# before expat's for every VTK library (see Utilities/ExpatReparseFix).
if (POLYSMOOTH_HAS_EXPAT_FIX)
  target_link_libraries(polysmooth PRIVATE PolySmooth::ExpatFix)
  target_compile_definitions(polysmooth PRIVATE POLYSMOOTH_HAS_EXPAT_FIX)
endif ()
target_link_libraries(polysmooth PRIVATE PolySmooth::Filters ${_polysmooth_cli_targets})
target_compile_definitions(polysmooth PRIVATE
  "POLYSMOOTH_VERSION=\"${PROJECT_VERSION}\""
  "POLYSMOOTH_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
if (POLYSMOOTH_SANITIZE)
  # The crash signals are left to the sanitizers' handlers (OutputFile.cxx).
  target_compile_definitions(polysmooth PRIVATE POLYSMOOTH_SANITIZE)
endif ()
if (X11_FOUND)
  target_link_libraries(polysmooth PRIVATE X11::X11)
  target_compile_definitions(polysmooth PRIVATE POLYSMOOTH_HAS_X11)
endif ()
# The object factory overrides (OpenGL render window, FreeType text, context 2D).
vtk_module_autoinit(TARGETS polysmooth MODULES ${_polysmooth_cli_targets})
set_target_properties(polysmooth PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS polysmooth RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)
install(FILES
  "${PROJECT_SOURCE_DIR}/Data/panel_noisy.vtp"
  "${PROJECT_SOURCE_DIR}/Data/panel_clean.vtp"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/polysmooth"
  COMPONENT runtime)
