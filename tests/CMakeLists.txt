find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(tableshade_core_tests
  FrameBufferTest.cxx
  KernelEdgeCaseTest.cxx
  RandomFrame.cxx
  ShadingKernelTest.cxx
  SpecularTableTest.cxx)
target_link_libraries(tableshade_core_tests PRIVATE TableShade::Core GTest::gtest_main)
gtest_discover_tests(tableshade_core_tests PROPERTIES LABELS "core")

# cmake --install, then a separate project finds and links the installed package.
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallCheck.cmake)
set_tests_properties(install_and_find_package PROPERTIES LABELS "install")

if(TARGET tableshade)
  add_test(NAME cli_default_scene
    COMMAND ${CMAKE_COMMAND} -DTABLESHADE=$<TARGET_FILE:tableshade>
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli-check
      -P ${CMAKE_CURRENT_SOURCE_DIR}/CliCheck.cmake)
  set_tests_properties(cli_default_scene PROPERTIES LABELS "cli")
endif()

if(TARGET TableShadeRendering)
  add_executable(tableshade_pass_tests PassGBufferTest.cxx)
  target_link_libraries(tableshade_pass_tests PRIVATE TableShade::Rendering VTK::FiltersSources
    VTK::RenderingOpenGL2 GTest::gtest_main)
  vtk_module_autoinit(TARGETS tableshade_pass_tests MODULES VTK::RenderingOpenGL2)
  gtest_discover_tests(tableshade_pass_tests PROPERTIES LABELS "pass" DISCOVERY_TIMEOUT 60)
endif()
