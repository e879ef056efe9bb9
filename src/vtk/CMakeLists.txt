# TableShade::Rendering: the render pass, a module of VTK's module system (vtk.module), so that
# it is wrapped for Python and other modules (the ParaView plugin's) depend on it by name.
include(${CMAKE_CURRENT_SOURCE_DIR}/Sources.cmake)
list(REMOVE_ITEM TABLESHADE_RENDERING_SOURCES vtkTableShadingPass.cxx)
file(GLOB tableshade_private_headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *.h)
list(REMOVE_ITEM tableshade_private_headers vtkTableShadingPass.h)
vtk_module_add_module(TableShade::Rendering
  CLASSES vtkTableShadingPass
  SOURCES ${TABLESHADE_RENDERING_SOURCES}
  PRIVATE_HEADERS ${tableshade_private_headers})
# The core is a plain CMake library; the pass's header hands out its FrameBuffer.
vtk_module_link(TableShade::Rendering PUBLIC TableShade::Core)
# Only what the export macro marks (vtkTableShadingPass) leaves the library: its internal parts
# (tableshade::rendering) are not part of its interface.
vtk_module_set_properties(TableShade::Rendering
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  POSITION_INDEPENDENT_CODE ON)
vtk_module_compile_options(TableShade::Rendering PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
