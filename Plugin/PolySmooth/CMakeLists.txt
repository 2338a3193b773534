# One plugin over the already-built module; each XML file describes one class of it.
paraview_add_plugin(PolySmooth
  VERSION            "${PROJECT_VERSION}"
  MODULES            PolySmooth::Filters
  SERVER_MANAGER_XML
    PolynomialSmoothing.xml
    MeshCurvatures.xml
    VertexDisplacement.xml
    ReflectionLines.xml
    SyntheticPanelSource.xml)
