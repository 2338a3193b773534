# One plugin over the already-built module; each XML file describes one class of it.
paraview_add_plugin(PolySmooth
  VERSION            "${PROJECT_VERSION}"
  MODULES            PolySmooth::Filters
  SOURCES            ConvergenceChartDefaults.cxx
  SERVER_MANAGER_XML
    PolynomialSmoothing.xml
    MeshCurvatures.xml
    VertexDisplacement.xml
    ReflectionLines.xml
    SyntheticPanelSource.xml)
# ConvergenceChartDefaults.cxx: the line chart of the Convergence port (proxies, on the client).
target_link_libraries(PolySmooth PRIVATE ParaView::RemotingServerManager)
