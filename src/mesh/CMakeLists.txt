# TableShade::MeshIO: reading and checking mesh files (and the file and message helpers the
# command line shares with it). A static library of the build only: the installed tableshade
# program holds it, and nothing else is installed.
include(${CMAKE_CURRENT_SOURCE_DIR}/Sources.cmake)
add_library(TableShadeMeshIO STATIC ${TABLESHADE_MESH_SOURCES})
add_library(TableShade::MeshIO ALIAS TableShadeMeshIO)
target_include_directories(TableShadeMeshIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(TableShadeMeshIO
  PUBLIC VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersGeometry VTK::FiltersSources
    VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)
target_compile_options(TableShadeMeshIO PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
