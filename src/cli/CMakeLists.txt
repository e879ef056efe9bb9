add_executable(tableshade main.cxx)
target_link_libraries(tableshade PRIVATE TableShade::Core VTK::CommonCore VTK::CommonDataModel
  VTK::IOImage)
target_compile_options(tableshade PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
vtk_module_autoinit(TARGETS tableshade MODULES VTK::CommonCore VTK::IOImage)
install(TARGETS tableshade RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
