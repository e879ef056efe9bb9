vtk_module_add_module(TableShade::vtkTableShadingViews
  CLASSES vtkPVRenderViewWithTableShading)
# The pass is the module TableShade::Rendering, which vtk.module names.

paraview_add_server_manager_xmls(XMLS TableShadingView.xml)
