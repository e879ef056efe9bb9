# One test of tableshade_add_image_test (TableShadeImageTest.cmake): run the command, compare
# its image with the baseline and its alternatives, leave pictures when none matches.
if(NOT MAX)
  set(MAX 2)
endif()
if(NOT WITHIN1)
  set(WITHIN1 99.5)
endif()
set(out "${WORK_DIR}/${NAME}.png")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
string(REPLACE "|" ";" command "${RUN}")
string(REPLACE "@OUTPUT@" "${out}" command "${command}")
execute_process(COMMAND ${command} RESULT_VARIABLE result OUTPUT_VARIABLE output
  ERROR_VARIABLE output)
if(result OR NOT EXISTS "${out}")
  message(FATAL_ERROR "${NAME}: the command failed (${result}) or wrote no ${out}:\n${output}")
endif()

if("$ENV{TABLESHADE_WRITE_BASELINES}" STREQUAL "1")
  configure_file("${out}" "${BASELINE}" COPYONLY)
  message("${NAME}: wrote the baseline ${BASELINE} (TABLESHADE_WRITE_BASELINES=1)")
  return()
endif()

# The baseline and its alternatives: NAME.png, NAME_1.png, NAME_2.png, ...
get_filename_component(directory "${BASELINE}" DIRECTORY)
get_filename_component(stem "${BASELINE}" NAME_WE)
set(candidates "")
if(EXISTS "${BASELINE}")
  list(APPEND candidates "${BASELINE}")
endif()
foreach(index RANGE 1 9)
  if(EXISTS "${directory}/${stem}_${index}.png")
    list(APPEND candidates "${directory}/${stem}_${index}.png")
  endif()
endforeach()
if(NOT candidates)
  message(FATAL_ERROR "${NAME}: no baseline ${BASELINE}; the new image is ${out}. To accept "
    "it after looking at it: TABLESHADE_WRITE_BASELINES=1 ctest -R '^${NAME}$'")
endif()
set(limits --max ${MAX} --within1 ${WITHIN1})
if(BACKGROUND)
  list(APPEND limits --background ${BACKGROUND})
endif()
set(report "")
set(matched "")
foreach(candidate IN LISTS candidates)
  execute_process(COMMAND "${TABLESHADE}" diff "${out}" "${candidate}" ${limits}
    RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  string(APPEND report "  against ${candidate}: ${output}")
  if(result EQUAL 0)
    set(matched "${candidate}")
    break()
  endif()
endforeach()
# The pictures against the baseline that matched, or else the first; and what a report of
# the run reads (tableshade report).
set(reference "${matched}")
if(NOT reference)
  list(GET candidates 0 reference)
endif()
set(heatmap "${WORK_DIR}/${NAME}-heatmap.png")
set(sheet "${WORK_DIR}/${NAME}-side-by-side.png")
execute_process(COMMAND "${TABLESHADE}" diff "${out}" "${reference}" ${limits}
  --heatmap "${heatmap}" --side-by-side "${sheet}" OUTPUT_VARIABLE figures ERROR_QUIET)
string(REGEX REPLACE "\n.*" "" figures "${figures}")
if(matched)
  set(status pass)
else()
  set(status fail)
endif()
file(WRITE "${WORK_DIR}/${NAME}.result" "name ${NAME}\nstatus ${status}\nimage ${out}\n"
  "baseline ${reference}\nheatmap ${heatmap}\nlimits --max ${MAX} --within1 ${WITHIN1}\n"
  "figures ${figures}\n")
if(matched)
  message("${NAME}: matches ${matched}:\n${report}")
  return()
endif()
message(FATAL_ERROR "${NAME}: no baseline within --max ${MAX} --within1 ${WITHIN1}:\n${report}"
  "the image:        ${out}\n"
  "the heatmap:      ${heatmap}\n"
  "the side-by-side: ${sheet}")
