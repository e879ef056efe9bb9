add_executable(tableshade main.cxx Arguments.cxx CellShapes.cxx ChildProcessRead.cxx
  DeclaredCounts.cxx DescriptorIo.cxx ImageDiff.cxx MeshReader.cxx
  ObjCheck.cxx PlyCheck.cxx PolyDataStream.cxx RenderCommand.cxx VtkMessages.cxx)
target_link_libraries(tableshade PRIVATE TableShade::Rendering
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::FiltersGeometry VTK::FiltersSources VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY
  VTK::IOXML VTK::RenderingCore VTK::RenderingOpenGL2)
target_compile_definitions(tableshade PRIVATE
  TABLESHADE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_compile_options(tableshade PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
vtk_module_autoinit(TARGETS tableshade MODULES VTK::RenderingOpenGL2 VTK::IOImage)
install(TARGETS tableshade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
