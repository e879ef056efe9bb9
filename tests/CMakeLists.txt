find_package(GTest REQUIRED)
include(GoogleTest)
# The scripts of several tests (mutated files, bad inputs, pictures, the report in a browser).
find_package(Python3 COMPONENTS Interpreter)

add_executable(tableshade_core_tests
  AllocationCounter.cxx
  CoveredColumnsTest.cxx
  MultisampleRecordsTest.cxx
  FrameBufferTest.cxx
  GBufferPackingTest.cxx
  HighwayTarget.cxx
  KernelEdgeCaseTest.cxx
  KernelTablePowerTest.cxx
  RandomFrame.cxx
  ShadingKernelTest.cxx
  SpecularTableTest.cxx
  TaskRunnerTest.cxx)
find_package(hwy REQUIRED)
target_link_libraries(tableshade_core_tests PRIVATE TableShade::Core TableShade::Testing hwy::hwy
  GTest::gtest_main)
gtest_discover_tests(tableshade_core_tests PROPERTIES LABELS "core")
# The kernel's tests once more on each narrower x86 target (HighwayTarget.cxx): the dispatch
# picks the widest one this CPU has, and the others would go untested here. SCALAR is what an
# x86-64 without SSSE3 runs. A target the CPU or the build lacks is skipped.
foreach(target AVX2 SSE4 SSSE3 SCALAR)
  add_test(NAME kernel_on_${target}
    COMMAND tableshade_core_tests
      --gtest_filter=ShadingKernel.*:KernelEdgeCases.*:KernelTablePower.*:CoveredColumns.*)
  set_tests_properties(kernel_on_${target} PROPERTIES
    LABELS "core" ENVIRONMENT "TABLESHADE_TEST_TARGET=${target}"
    SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()

# The set-up scripts beside Debian's own VTK: no package that would remove it, the VTK-only
# configuration (stubs for dpkg-query and apt-get: nothing is installed).
add_test(NAME scripts_keep_debian_vtk
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/keep_debian_vtk.sh)
set_tests_properties(scripts_keep_debian_vtk PROPERTIES LABELS "scripts" TIMEOUT 120)
add_test(NAME scripts_vtk_root_guards
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/vtk_root_guards.sh)
set_tests_properties(scripts_vtk_root_guards PROPERTIES LABELS "scripts" TIMEOUT 120
  SKIP_RETURN_CODE 77)

# cmake --install, then a separate project finds and links the installed package.
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DPYTHON_DESTINATION=${TABLESHADE_PYTHON_DESTINATION}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallCheck.cmake)
set_tests_properties(install_and_find_package PROPERTIES LABELS "install"
  FIXTURES_SETUP installed_prefix)
if(TARGET tableshade)
  # Another project's regression images, through the installed package's
  # tableshade_add_image_test (tests/downstream).
  add_test(NAME downstream_image_tests
    COMMAND ${CMAKE_COMMAND} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-check/prefix
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
      -DBUNNY=${PROJECT_SOURCE_DIR}/data/bunny.ply
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream -DTABLESHADE=$<TARGET_FILE:tableshade>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/DownstreamImageCheck.cmake)
  set_tests_properties(downstream_image_tests PROPERTIES LABELS "install;image" TIMEOUT 600
    FIXTURES_REQUIRED installed_prefix FIXTURES_SETUP image_report)
  # That run's HTML report in headless Chromium (Debian's chromium package).
  find_program(TABLESHADE_CHROMIUM NAMES chromium chromium-browser)
  if(TABLESHADE_CHROMIUM AND Python3_Interpreter_FOUND)
    add_test(NAME report_in_a_browser
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_in_a_browser.py
        ${TABLESHADE_CHROMIUM} ${CMAKE_CURRENT_BINARY_DIR}/downstream/report.html
        ${CMAKE_CURRENT_BINARY_DIR}/report-screenshot)
    set_tests_properties(report_in_a_browser PROPERTIES LABELS "image" TIMEOUT 300
      FIXTURES_REQUIRED image_report)
  else()
    message(STATUS "TableShade: no chromium (or Python), report_in_a_browser is skipped")
  endif()
endif()

if(TARGET tableshade)
  add_test(NAME cli_default_scene
    COMMAND ${CMAKE_COMMAND} -DTABLESHADE=$<TARGET_FILE:tableshade>
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli-check
      -DMESH=${PROJECT_SOURCE_DIR}/data/bunny.ply
      -DCRASHERS=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/mesh-crashers
      -P ${CMAKE_CURRENT_SOURCE_DIR}/CliCheck.cmake)
  set_tests_properties(cli_default_scene PROPERTIES LABELS "cli")
  # Byte-identical images run after run, whatever the thread count (about 40 s).
  add_test(NAME cli_deterministic
    COMMAND ${CMAKE_COMMAND} -DTABLESHADE=$<TARGET_FILE:tableshade>
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/determinism
      -DMESH=${PROJECT_SOURCE_DIR}/data/bunny.ply -DRUNS=50
      -P ${CMAKE_CURRENT_SOURCE_DIR}/DeterminismCheck.cmake)
  set_tests_properties(cli_deterministic PROPERTIES LABELS "cli" TIMEOUT 600)
  find_program(TABLESHADE_PRLIMIT prlimit)
  if(TABLESHADE_PRLIMIT)
    add_test(NAME cli_out_of_memory
      COMMAND ${CMAKE_COMMAND} -DTABLESHADE=$<TARGET_FILE:tableshade> -DPRLIMIT=${TABLESHADE_PRLIMIT}
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/OutOfMemoryCheck.cmake)
    set_tests_properties(cli_out_of_memory PROPERTIES LABELS "cli")
  else()
    message(STATUS "TableShade: no prlimit, the out-of-memory test is skipped")
  endif()
  # The mesh reader's cell check, its check of compressed XML headers, and the stream that
  # brings the mesh back from its reading process (TableShade::MeshIO).
  add_executable(tableshade_cli_tests CellShapesTest.cxx DeclaredCountsTest.cxx
    PolyDataStreamTest.cxx)
  target_link_libraries(tableshade_cli_tests PRIVATE TableShade::MeshIO VTK::CommonCore
    VTK::CommonDataModel GTest::gtest_main)
  gtest_discover_tests(tableshade_cli_tests PROPERTIES LABELS "cli")
  # 300 mutants of small files of every format, the same every run (seed 1): each must render
  # or be refused with one line. About 35 s.
  if(Python3_Interpreter_FOUND)
    add_test(NAME cli_mutated_files
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/mutate_mesh_files.py
        $<TARGET_FILE:tableshade> ${CMAKE_CURRENT_BINARY_DIR}/cli-mutants 300 1)
    set_tests_properties(cli_mutated_files PROPERTIES LABELS "cli;fuzz" TIMEOUT 600)
    # Image files that crashed or hung diff, no display, outputs that were lost or replaced a
    # device, links (tests/ROBUSTNESS.md, issue 30).
    add_test(NAME cli_bad_files_and_outputs
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_robustness.py
        $<TARGET_FILE:tableshade> ${PROJECT_SOURCE_DIR}/data/bunny.ply
        ${CMAKE_CURRENT_BINARY_DIR}/cli-robustness)
    set_tests_properties(cli_bad_files_and_outputs PROPERTIES LABELS "cli" TIMEOUT 300)
    # tableshade diff --heatmap and --side-by-side.
    add_test(NAME cli_diff_pictures
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_diff_pictures.py
        $<TARGET_FILE:tableshade> ${CMAKE_CURRENT_BINARY_DIR}/cli-diff-pictures)
    set_tests_properties(cli_diff_pictures PROPERTIES LABELS "cli" TIMEOUT 120)
  else()
    message(STATUS "TableShade: no Python 3 interpreter, the mutated-files test and "
                   "cli_bad_files_and_outputs are skipped")
  endif()
endif()

if(TARGET TableShade::Rendering)
  # The G-buffer tests query GL state themselves (glGetIntegerv).
  find_package(OpenGL REQUIRED COMPONENTS OpenGL)
  add_executable(tableshade_pass_tests AllocationCounter.cxx HalfwayOracle.cxx
    HalfwayOracleTest.cxx PassBehaviourTest.cxx PassCompositeDepthTest.cxx PassGBufferTest.cxx
    PassMultisampleTest.cxx PassRobustnessTest.cxx
    VtkStateCheck.cxx WindowImage.cxx)
  target_link_libraries(tableshade_pass_tests PRIVATE TableShade::Rendering TableShade::Testing
    VTK::FiltersCore
    VTK::FiltersSources VTK::IOImage VTK::IOPLY VTK::RenderingOpenGL2 OpenGL::OpenGL GTest::gtest_main)
  target_compile_definitions(tableshade_pass_tests PRIVATE
    TABLESHADE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  vtk_module_autoinit(TARGETS tableshade_pass_tests MODULES VTK::RenderingOpenGL2)
  gtest_discover_tests(tableshade_pass_tests PROPERTIES LABELS "pass" DISCOVERY_TIMEOUT 60)
  # The behaviour and robustness suites once more in multisampled windows (4 samples), as VTK's
  # default window draws; the 8K window stays single-sampled (7.6 GiB resident with 4 samples).
  gtest_discover_tests(tableshade_pass_tests
    TEST_FILTER "PassBehaviour.*:PassRobustness.*-PassRobustness.EightKWindowWithinStatedMemory"
    TEST_SUFFIX ".msaa4"
    PROPERTIES LABELS "pass" ENVIRONMENT "TABLESHADE_TEST_MULTISAMPLES=4"
    DISCOVERY_TIMEOUT 60)

  # Issue 26's configuration matrix: the pass against VTK's own image, cell by cell.
  add_executable(tableshade_fidelity_tests FidelityMatrixTest.cxx VtkStateCheck.cxx
    WindowImage.cxx)
  target_link_libraries(tableshade_fidelity_tests PRIVATE TableShade::Rendering
    VTK::FiltersCore VTK::FiltersSources VTK::FiltersTexture VTK::IOImage VTK::IOPLY
    VTK::RenderingAnnotation VTK::RenderingFreeType VTK::RenderingOpenGL2 GTest::gtest_main)
  target_compile_definitions(tableshade_fidelity_tests PRIVATE
    TABLESHADE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  vtk_module_autoinit(TARGETS tableshade_fidelity_tests
    MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
  gtest_discover_tests(tableshade_fidelity_tests NO_PRETTY_VALUES PROPERTIES LABELS "fidelity"
    SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" DISCOVERY_TIMEOUT 60)
endif()

# The pass from Python (the wrapping, cmake/TableShadePython.cmake), as a VTK script uses it:
# under pvpython (ParaView's VTK) and Debian's /usr/bin/python3, which imports the same
# vtkmodules, with the build tree's package on PYTHONPATH.
if(DEFINED TABLESHADE_PYTHONPATH)
  find_program(TABLESHADE_PVPYTHON_FOR_PASS pvpython)
  set(interpreters "python3|/usr/bin/python3")
  if(TABLESHADE_PVPYTHON_FOR_PASS)
    list(APPEND interpreters "pvpython|${TABLESHADE_PVPYTHON_FOR_PASS}")
  endif()
  foreach(interpreter IN LISTS interpreters)
    string(REPLACE "|" ";" interpreter "${interpreter}")
    list(GET interpreter 0 name)
    list(GET interpreter 1 program)
    add_test(NAME python_pass_${name}
      COMMAND "${program}" "${CMAKE_CURRENT_SOURCE_DIR}/python/pass_from_python.py")
    set_tests_properties(python_pass_${name} PROPERTIES LABELS "python" TIMEOUT 180
      ENVIRONMENT "PYTHONPATH=${TABLESHADE_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# Regression images:
# tableshade_image_test(NAME ARGS args... [NATIVE] [COVERED_SHARE P] [MULTISAMPLED_LIT_SHARE L])
# renders data/bunny.ply with the pass at 480x270 and compares with data/baselines/NAME.png,
# and with NATIVE also with VTK's own rendering of the same scene. The pixels the pass shaded
# must be those VTK's image covers (with translucent geometry, at least P% of them). Each scene
# is drawn single-sampled (image_NAME), in VTK's default window, which multisamples
# (image_NAME_msaa, baseline NAME_msaa.png), and with NATIVE at 4 samples against VTK only
# (image_NAME_msaa4). All the shaded pixels must be lit; multisampled, at least L% where vertex
# colors extrapolated past an edge keep VTK's own color.
function(tableshade_image_test name)
  cmake_parse_arguments(PARSE_ARGV 1 image "NATIVE" "COVERED_SHARE;MULTISAMPLED_LIT_SHARE" "ARGS")
  set(variants "${name}|--multisamples|0|${name}" "${name}_msaa||${name}_msaa")
  if(image_NATIVE)
    list(APPEND variants "${name}_msaa4|--multisamples|4|")
  endif()
  foreach(variant IN LISTS variants)
    string(REPLACE "|" ";" parts "${variant}")
    list(GET parts 0 test)
    list(SUBLIST parts 1 -1 rest)
    list(POP_BACK rest baseline)
    list(FILTER rest EXCLUDE REGEX "^$")
    set(scene "${PROJECT_SOURCE_DIR}/data/bunny.ply;--size;480x270;${image_ARGS};${rest}")
    string(REPLACE ";" "|" scene "${scene}")
    if(baseline)
      set(baseline "${PROJECT_SOURCE_DIR}/data/baselines/${baseline}.png")
    endif()
    set(lit_share 100)
    if(test MATCHES "_msaa" AND image_MULTISAMPLED_LIT_SHARE)
      set(lit_share ${image_MULTISAMPLED_LIT_SHARE})
    endif()
    add_test(NAME image_${test}
      COMMAND ${CMAKE_COMMAND} -DTABLESHADE=$<TARGET_FILE:tableshade> -DNAME=${test}
        "-DSCENE_ARGS=${scene}" -DNATIVE=${image_NATIVE} -DCOVERED_SHARE=${image_COVERED_SHARE}
        -DLIT_SHARE=${lit_share}
        -DBASELINE=${baseline}
        -DBACKGROUND=0.1,0.12,0.18
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/images
        -P ${CMAKE_CURRENT_SOURCE_DIR}/ImageCheck.cmake)
    set_tests_properties(image_${test} PROPERTIES LABELS "image")
  endforeach()
endfunction()

if(TARGET tableshade)
  # Headlight only: VTK's headlight path is the halfway model with an infinite viewer.
  tableshade_image_test(headlight NATIVE ARGS --lights headlight --viewer infinite
    --azimuth 20 --elevation 10)
  tableshade_image_test(headlight_parallel NATIVE ARGS --lights headlight --viewer infinite
    --parallel --azimuth -30)
  # Several lights: VTK's light-kit path is the reflection model with a local viewer.
  tableshade_image_test(kit_two_actors NATIVE ARGS --lights kit --model reflection
    --extra-sphere --azimuth 20 --elevation 10)
  # Parallel projection under the kit, as VTK shades it (SetSpecularModelToAsVTK): its viewer
  # vector is normalize(-position) there too.
  tableshade_image_test(kit_parallel NATIVE ARGS --lights kit --model vtk --parallel
    --azimuth 30 --elevation 15)
  tableshade_image_test(eight_lights NATIVE ARGS --lights 8 --model reflection
    --specular-power 80 --specular 0.8)
  # Point scalars are vertex colors: multisampled, 0.5% of the pixels step aside (measured 78
  # of 15669 at 4 samples).
  tableshade_image_test(scalars NATIVE MULTISAMPLED_LIT_SHARE 99 ARGS --lights kit
    --model reflection --elevation-scalars --scalars Elevation --azimuth 40)
  tableshade_image_test(positional_spot NATIVE ARGS --lights spot --model reflection
    --extra-sphere)
  # The glass sphere reaches beyond the bunny: the bunny is 87% of the pixels VTK covers.
  tableshade_image_test(translucent_over_opaque NATIVE COVERED_SHARE 80 ARGS --lights headlight
    --viewer infinite --glass 0.4)
  # The patent's own model with several lights: no VTK counterpart, baseline only (the pass's
  # agreement with the double-precision reference is PassGBuffer.MatchesTheReference...).
  tableshade_image_test(halfway_kit ARGS --lights kit --model halfway --extra-sphere)
endif()

# The ParaView plugin, through pvbatch, pvpython, pvserver and mpiexec.
if(TARGET TableShading AND TARGET tableshade)
  add_subdirectory(paraview)
endif()

# libFuzzer over the kernel's inputs (needs clang and its runtime, libclang-rt-14-dev).
find_program(TABLESHADE_CLANGXX NAMES clang++-14 clang++)
if(TABLESHADE_CLANGXX)
  add_test(NAME kernel_fuzzer
    COMMAND ${CMAKE_COMMAND} -DCLANG=${TABLESHADE_CLANGXX}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fuzz -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz
      -DSECONDS=60 -P ${CMAKE_CURRENT_SOURCE_DIR}/FuzzCheck.cmake)
  set_tests_properties(kernel_fuzzer PROPERTIES LABELS "fuzz" TIMEOUT 600)
else()
  message(STATUS "TableShade: clang++ not found, the kernel fuzzer test is skipped")
endif()

# 2,000 frames with AddressSanitizer and LeakSanitizer, OpenGL errors checked after each stage.
if(TARGET TableShade::Rendering)
  add_test(NAME long_run_sanitized
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/longrun
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/longrun -DVTK_DIR=${VTK_DIR} -DFRAMES=2000
      -P ${CMAKE_CURRENT_SOURCE_DIR}/LongRunCheck.cmake)
  set_tests_properties(long_run_sanitized PROPERTIES LABELS "sanitize" TIMEOUT 900
    FIXTURES_SETUP sanitized_build)
  # The arrangements of passes the pass refuses, in the same AddressSanitizer build.
  add_test(NAME pass_nesting_sanitized
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
      ${CMAKE_CURRENT_BINARY_DIR}/longrun/nested_passes)
  set_tests_properties(pass_nesting_sanitized PROPERTIES LABELS "sanitize;pass" TIMEOUT 300
    FIXTURES_REQUIRED sanitized_build)
  # The command line's second round of bad input, built with AddressSanitizer in the same
  # build: each case still one line and exit 2, nothing the sanitizer reports.
  if(Python3_Interpreter_FOUND)
    add_test(NAME cli_bad_files_sanitized
      COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
        ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_robustness.py
        ${CMAKE_CURRENT_BINARY_DIR}/longrun/tableshade_sanitized
        ${PROJECT_SOURCE_DIR}/data/bunny.ply ${CMAKE_CURRENT_BINARY_DIR}/cli-robustness-sanitized)
    set_tests_properties(cli_bad_files_sanitized PROPERTIES LABELS "sanitize;cli" TIMEOUT 600
      FIXTURES_REQUIRED sanitized_build)
  endif()
endif()
