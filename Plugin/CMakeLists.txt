# The ParaView plugin: a thin layer over the VTK module PolySmooth::Filters (built by the top-level
# vtk_module_build), made of the server-manager XML in PolySmooth/. paraview_plugin_build enters
# PolySmooth/, where paraview_add_plugin wraps the module for the client-server layer.
#
# Build tree:   <build>/lib/paraview-<major.minor>/plugins/PolySmooth/PolySmooth.so
# Install tree: <prefix>/lib/paraview-<major.minor>/plugins/PolySmooth/PolySmooth.so
# and next to the plugin folder polysmooth.plugins.xml, a plugin configuration file for
# PV_PLUGIN_CONFIG_FILE. Both folders work with PV_PLUGIN_PATH and Tools > Manage Plugins.

# Relative to the library folder (lib/), in the build and the install tree alike; the tests of
# the installed plugin (Testing/Plugin) read it too.
set(POLYSMOOTH_PLUGIN_SUBDIRECTORY
  "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  CACHE INTERNAL "Where the PolySmooth plugin folder goes, relative to the library folder")

paraview_plugin_scan(
  PLUGIN_FILES            "${CMAKE_CURRENT_SOURCE_DIR}/PolySmooth/paraview.plugin"
  PROVIDES_PLUGINS        polysmooth_plugins
  ENABLE_BY_DEFAULT       ON
  HIDE_PLUGINS_FROM_CACHE ON)

paraview_plugin_build(
  PLUGINS               ${polysmooth_plugins}
  RUNTIME_DESTINATION   "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION   "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY  "${POLYSMOOTH_PLUGIN_SUBDIRECTORY}"
  PLUGINS_FILE_NAME     "polysmooth.plugins.xml"
  INSTALL_HEADERS       OFF)
