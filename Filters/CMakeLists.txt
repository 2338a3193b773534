set(classes
  vtkMeshCurvatures
  vtkPolynomialSmoothingFilter
  vtkReflectionLinesFilter
  vtkSyntheticPanelSource
  vtkVertexDisplacementFilter)
# TEMPORARY while the classes are written in parallel: only those present are built.
set(present_classes)
foreach (class IN LISTS classes)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${class}.cxx")
    list(APPEND present_classes ${class})
  endif ()
endforeach ()

# One idea each, shared by every filter of the module (not installed).
set(private_classes
  vtkPolySmoothLocalFit
  vtkPolySmoothNormals
  vtkPolySmoothTopology)

vtk_module_add_module(PolySmooth::Filters
  CLASSES ${present_classes}
  PRIVATE_CLASSES ${private_classes})
vtk_module_link(PolySmooth::Filters PRIVATE Eigen3::Eigen)
