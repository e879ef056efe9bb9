# One regression-image test: render SCENE_ARGS with the pass; compare with the committed
# baseline (if BASELINE is set) and with VTK's own rendering of the same scene (if NATIVE),
# both within SPEC's tolerance: every channel within 2/255, at least 99.5% of covered pixels
# within 1/255.
set(out "${WORK_DIR}/${NAME}.png")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(REMOVE "${out}" "${WORK_DIR}/${NAME}-native.png")
string(REPLACE "|" ";" arguments "${SCENE_ARGS}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
    ERROR_VARIABLE error)
  message("${output}${error}")
  if(result)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif()
endfunction()

run("${TABLESHADE}" render ${arguments} -o "${out}")
set(limits --max 2 --within1 99.5 --background ${BACKGROUND})
if(NATIVE)
  run("${TABLESHADE}" render ${arguments} --native -o "${WORK_DIR}/${NAME}-native.png")
  message("against VTK's own shading:")
  run("${TABLESHADE}" diff "${out}" "${WORK_DIR}/${NAME}-native.png" ${limits})
endif()
if(BASELINE)
  if(NOT EXISTS "${BASELINE}")
    message(FATAL_ERROR "no baseline ${BASELINE}; the new image is ${out}")
  endif()
  message("against the baseline:")
  run("${TABLESHADE}" diff "${out}" "${BASELINE}" ${limits})
endif()
