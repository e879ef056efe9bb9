vtk_module_add_module(TableShade::vtkTableShadingViews
  CLASSES vtkPVRenderViewWithTableShading)
# The pass itself is TableShade::Rendering, a plain CMake library (not a VTK module), so it
# is linked here rather than listed in vtk.module; the view's header only forward-declares it.
vtk_module_link(TableShade::vtkTableShadingViews PRIVATE TableShade::Rendering)

paraview_add_server_manager_xmls(XMLS TableShadingView.xml)
