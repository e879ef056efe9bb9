# tests/downstream against the installed package (PREFIX, which install_and_find_package made):
# its three image tests pass against their baselines; with two baselines swapped they fail and
# leave the image, the heatmap and the side-by-side; an alternative baseline (_1) is taken; and
# TABLESHADE_WRITE_BASELINES=1 writes a baseline on purpose.
file(REMOVE_RECURSE "${WORK_DIR}")
set(build "${WORK_DIR}/build")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  set(result "${result}" PARENT_SCOPE)
  set(output "${output}" PARENT_SCOPE)
endfunction()
function(configure baselines)
  run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${build}" "-DCMAKE_PREFIX_PATH=${PREFIX}"
    "-DBUNNY=${BUNNY}" "-DBASELINES=${baselines}")
  if(result)
    message(FATAL_ERROR "configuring tests/downstream failed:\n${output}")
  endif()
endfunction()
function(expect_ctest expected)
  run(${CMAKE_COMMAND} -E chdir "${build}" ${CMAKE_CTEST_COMMAND} --output-on-failure ${ARGN})
  message("ctest ${ARGN}: exit ${result}\n${output}")
  set(output "${output}" PARENT_SCOPE)
  if(expected STREQUAL "pass" AND result)
    message(FATAL_ERROR "the downstream image tests should pass")
  elseif(expected STREQUAL "fail" AND NOT result)
    message(FATAL_ERROR "the downstream image tests should fail")
  endif()
endfunction()

configure("${SOURCE_DIR}/baselines")
run(${CMAKE_COMMAND} --build "${build}")
if(result)
  message(FATAL_ERROR "building tests/downstream failed:\n${output}")
endif()
expect_ctest(pass)

# Two baselines swapped: both tests fail, each leaving its three pictures; the third passes.
set(perturbed "${WORK_DIR}/perturbed")
file(MAKE_DIRECTORY "${perturbed}")
configure_file("${SOURCE_DIR}/baselines/bunny_kit.png" "${perturbed}/sphere_spot.png" COPYONLY)
configure_file("${SOURCE_DIR}/baselines/sphere_spot.png" "${perturbed}/bunny_kit.png" COPYONLY)
configure_file("${SOURCE_DIR}/baselines/cone_program.png" "${perturbed}/cone_program.png" COPYONLY)
configure("${perturbed}")
expect_ctest(fail)
if(NOT output MATCHES "2 tests failed out of 3")
  message(FATAL_ERROR "two of the three tests should fail")
endif()
foreach(test bunny_kit sphere_spot)
  foreach(picture "${test}.png" "${test}-heatmap.png" "${test}-side-by-side.png")
    if(NOT EXISTS "${build}/tableshade-images/${test}/${picture}")
      message(FATAL_ERROR "the failing ${test} left no ${picture}")
    endif()
  endforeach()
  if(NOT output MATCHES "tableshade-images/${test}/${test}-heatmap.png")
    message(FATAL_ERROR "the failing ${test} did not print where its heatmap is")
  endif()
endforeach()

# The report of that run: failures first, the figures and the pictures inlined.
run("${TABLESHADE}" report "${build}/tableshade-images" -o "${WORK_DIR}/report.html")
message("tableshade report: ${output}")
file(READ "${WORK_DIR}/report.html" page)
if(result OR NOT output MATCHES "2 of 3 tests failed" OR NOT page MATCHES
    "<h1>Image tests: 2 of 3 failed</h1>.*(bunny_kit|sphere_spot) <span class=\"status\">FAILED.*cone_program <span class=\"status\">passed")
  message(FATAL_ERROR "the report does not list the two failures first")
endif()
string(REGEX MATCHALL "<img alt=" inlined "${page}")
list(LENGTH inlined pictures)
if(NOT pictures EQUAL 9)
  message(FATAL_ERROR "the report inlines ${pictures} pictures, not 3 for each of 3 tests")
endif()

# An alternative baseline that matches is enough.
configure_file("${SOURCE_DIR}/baselines/bunny_kit.png" "${perturbed}/bunny_kit_1.png" COPYONLY)
expect_ctest(pass -R "^bunny_kit$")

# A baseline written on purpose, and only then.
set(ENV{TABLESHADE_WRITE_BASELINES} 1)
expect_ctest(pass -R "^sphere_spot$")
unset(ENV{TABLESHADE_WRITE_BASELINES})
expect_ctest(pass -R "^sphere_spot$")
