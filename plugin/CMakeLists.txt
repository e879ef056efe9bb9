# The ParaView plugin "TableShading": a render view whose geometry is table-shaded by
# TableShade::Rendering (the same vtkTableShadingPass VTK applications use). Built only when
# the top-level CMakeLists.txt found ParaView 5.11.
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/TableShading/paraview.plugin"
  PROVIDES_PLUGINS tableshade_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

# The plugin lands in <build>/lib/paraview-5.11/plugins/TableShading/TableShading.so (and the
# same below the install prefix), next to a TableShading.plugins.xml that PV_PLUGIN_PATH users
# can point at.
paraview_plugin_build(
  PLUGINS ${tableshade_plugins}
  TARGET TableShadePlugins
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME "TableShading.plugins.xml"
  INSTALL_HEADERS OFF
  ADD_INSTALL_RPATHS ON)
