# TableShade::Rendering: the render pass, for any VTK application.
include(GenerateExportHeader)
include(${CMAKE_CURRENT_SOURCE_DIR}/Sources.cmake)
add_library(TableShadeRendering ${TABLESHADE_RENDERING_SOURCES})
add_library(TableShade::Rendering ALIAS TableShadeRendering)
# Only what the export macro marks (vtkTableShadingPass) leaves the library: its internal parts
# (tableshade::rendering) are not part of its interface.
set_target_properties(TableShadeRendering PROPERTIES
  EXPORT_NAME Rendering
  OUTPUT_NAME tableshade-rendering
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
generate_export_header(TableShadeRendering
  BASE_NAME VTKTABLESHADERENDERING
  EXPORT_FILE_NAME vtkTableShadeRenderingModule.h)
target_include_directories(TableShadeRendering PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tableshade>)
target_link_libraries(TableShadeRendering
  PUBLIC TableShade::Core VTK::RenderingOpenGL2 VTK::RenderingCore VTK::CommonCore
  PRIVATE VTK::CommonMath VTK::CommonDataModel VTK::glew)
target_compile_options(TableShadeRendering PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

install(TARGETS TableShadeRendering EXPORT TableShadeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES vtkTableShadingPass.h ${CMAKE_CURRENT_BINARY_DIR}/vtkTableShadeRenderingModule.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tableshade)
