set(classes
  vtkMeshCurvatures
  vtkPolynomialSmoothingFilter
  vtkReflectionLinesFilter
  vtkSyntheticPanelSource
  vtkVertexDisplacementFilter)

# One idea each, shared by every filter of the module (not installed).
set(private_classes
  vtkPolySmoothDistributed
  vtkPolySmoothLocalFit
  vtkPolySmoothNormals
  vtkPolySmoothRobust
  vtkPolySmoothTopology)

vtk_module_add_module(PolySmooth::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS vtkPolySmoothNoiseStream.h)
vtk_module_link(PolySmooth::Filters PRIVATE Eigen3::Eigen)
