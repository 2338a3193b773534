set(classes
  vtkMeshCurvatures
  vtkPolynomialSmoothingFilter
  vtkReflectionLinesFilter
  vtkSyntheticPanelSource
  vtkVertexDisplacementFilter)

# One idea each, shared by every filter of the module (not installed).
set(private_classes
  vtkPolySmoothAuto
  vtkPolySmoothDistributed
  vtkPolySmoothLocalFit
  vtkPolySmoothNormals
  vtkPolySmoothRobust
  vtkPolySmoothTopology)

vtk_module_add_module(PolySmooth::Filters
  CLASSES ${classes}
  SOURCES vtkPolySmoothSetGet.cxx
  HEADERS vtkPolySmoothSetGet.h
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS vtkPolySmoothNoiseStream.h)
vtk_module_link(PolySmooth::Filters PRIVATE Eigen3::Eigen)

# The private helpers are exported for the tests and the benchmark, but nothing interposes
# them: calls inside the library bind directly (no PLT) and may be inlined. The same code
# and the same bits, fewer indirect calls in the hot loops.
if (CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  vtk_module_compile_options(PolySmooth::Filters PRIVATE -fno-semantic-interposition)
endif ()
