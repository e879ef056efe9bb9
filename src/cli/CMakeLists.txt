include(${CMAKE_CURRENT_SOURCE_DIR}/Sources.cmake)
add_executable(tableshade ${TABLESHADE_CLI_SOURCES})
# zlib: the PNG check inflates the image data before libpng sees it.
find_package(ZLIB REQUIRED)
target_link_libraries(tableshade PRIVATE TableShade::Rendering TableShade::MeshIO
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2 ZLIB::ZLIB)
target_compile_definitions(tableshade PRIVATE
  TABLESHADE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Xlib: the command asks for a display itself before VTK, which aborts without one.
find_package(X11)
if(X11_FOUND)
  target_link_libraries(tableshade PRIVATE X11::X11)
  target_compile_definitions(tableshade PRIVATE TABLESHADE_HAVE_X11)
endif()
target_compile_options(tableshade PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
vtk_module_autoinit(TARGETS tableshade MODULES VTK::RenderingOpenGL2 VTK::IOImage)
# Exported as TableShade::tableshade: other projects' image tests run it
# (tableshade_add_image_test, cmake/TableShadeImageTest.cmake).
install(TARGETS tableshade EXPORT TableShadeTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_executable(TableShade::tableshade ALIAS tableshade)
