# Another project's regression images through an installed TableShade: three scenes with
# tableshade_add_image_test, two from the command line's options and one from a program of
# the project's own (tests/DownstreamImageCheck.cmake drives it).
cmake_minimum_required(VERSION 3.16)
project(TableShadeDownstream LANGUAGES C CXX)
find_package(TableShade REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources IOImage RenderingCore RenderingOpenGL2)
enable_testing()
set(BUNNY "" CACHE FILEPATH "data/bunny.ply of TableShade's sources")
set(BASELINES "${CMAKE_CURRENT_SOURCE_DIR}/baselines" CACHE PATH "where the baselines are")

tableshade_add_image_test(NAME bunny_kit BASELINE ${BASELINES}/bunny_kit.png
  MESH ${BUNNY} OPTIONS --size 320x240 --lights kit --model vtk)
tableshade_add_image_test(NAME sphere_spot BASELINE ${BASELINES}/sphere_spot.png
  MESH sphere:5000 OPTIONS --size 320x240 --lights spot --specular-power 60)

add_executable(render_cone render_cone.cxx)
target_link_libraries(render_cone PRIVATE TableShade::Rendering VTK::FiltersSources VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS render_cone MODULES VTK::RenderingOpenGL2 VTK::IOImage)
tableshade_add_image_test(NAME cone_program BASELINE ${BASELINES}/cone_program.png
  COMMAND $<TARGET_FILE:render_cone> @OUTPUT@)
