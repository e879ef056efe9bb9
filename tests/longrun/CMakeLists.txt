# The long run, built on its own with AddressSanitizer/LeakSanitizer and OpenGL error checks,
# from the same sources as the project (tests/LongRunCheck.cmake drives it); and the command
# line, for its bad-input checks under the sanitizer (cli_bad_files_sanitized).
cmake_minimum_required(VERSION 3.16)
project(TableShadeLongRun LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(glm REQUIRED)
find_package(hwy REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore
  FiltersGeometry FiltersSources IOGeometry IOImage IOLegacy IOPLY IOXML RenderingCore
  RenderingOpenGL2 glew)
find_package(ZLIB REQUIRED)
find_package(X11)
find_package(OpenGL REQUIRED)
set(src ${CMAKE_CURRENT_SOURCE_DIR}/../../src)
add_compile_options(-fsanitize=address -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address)
include(${src}/core/Sources.cmake)
list(TRANSFORM TABLESHADE_CORE_SOURCES PREPEND ${src}/core/)
add_library(core STATIC ${TABLESHADE_CORE_SOURCES})
target_include_directories(core PUBLIC ${src}/core)
target_compile_definitions(core PRIVATE HWY_COMPILE_ONLY_STATIC=1)
target_link_libraries(core PUBLIC glm::glm PRIVATE hwy::hwy)
include(GenerateExportHeader)
include(${src}/vtk/Sources.cmake)
list(TRANSFORM TABLESHADE_RENDERING_SOURCES PREPEND ${src}/vtk/)
add_library(rendering STATIC ${TABLESHADE_RENDERING_SOURCES})
generate_export_header(rendering BASE_NAME VTKTABLESHADERENDERING
  EXPORT_FILE_NAME vtkTableShadeRenderingModule.h)
target_include_directories(rendering PUBLIC ${src}/vtk ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(rendering PRIVATE TABLESHADE_CHECK_GL_ERRORS
  VTKTABLESHADERENDERING_STATIC_DEFINE)
target_link_libraries(rendering PUBLIC core VTK::RenderingOpenGL2 VTK::RenderingCore VTK::glew OpenGL::GL)
add_executable(long_run LongRun.cxx)
target_compile_definitions(long_run PRIVATE VTKTABLESHADERENDERING_STATIC_DEFINE)
target_link_libraries(long_run PRIVATE rendering VTK::FiltersSources)
vtk_module_autoinit(TARGETS long_run MODULES VTK::RenderingOpenGL2)
add_executable(nested_passes NestedPasses.cxx)
target_compile_definitions(nested_passes PRIVATE VTKTABLESHADERENDERING_STATIC_DEFINE)
target_link_libraries(nested_passes PRIVATE rendering VTK::FiltersSources)
vtk_module_autoinit(TARGETS nested_passes MODULES VTK::RenderingOpenGL2)

include(${src}/mesh/Sources.cmake)
list(TRANSFORM TABLESHADE_MESH_SOURCES PREPEND ${src}/mesh/)
add_library(mesh_io STATIC ${TABLESHADE_MESH_SOURCES})
target_include_directories(mesh_io PUBLIC ${src}/mesh)
target_link_libraries(mesh_io PUBLIC VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersGeometry VTK::FiltersSources
  VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)
include(${src}/cli/Sources.cmake)
list(TRANSFORM TABLESHADE_CLI_SOURCES PREPEND ${src}/cli/)
add_executable(tableshade_sanitized ${TABLESHADE_CLI_SOURCES})
target_compile_definitions(tableshade_sanitized PRIVATE VTKTABLESHADERENDERING_STATIC_DEFINE
  TABLESHADE_DATA_DIR="${src}/../data")
target_link_libraries(tableshade_sanitized PRIVATE rendering mesh_io VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersGeometry VTK::FiltersSources
  VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::RenderingCore
  VTK::RenderingOpenGL2 ZLIB::ZLIB)
if(X11_FOUND)
  target_link_libraries(tableshade_sanitized PRIVATE X11::X11)
  target_compile_definitions(tableshade_sanitized PRIVATE TABLESHADE_HAVE_X11)
endif()
vtk_module_autoinit(TARGETS tableshade_sanitized MODULES VTK::RenderingOpenGL2 VTK::IOImage)
