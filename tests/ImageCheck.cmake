# One regression-image test: render SCENE_ARGS with the pass; compare with the committed
# baseline (if BASELINE is set) and with VTK's own rendering of the same scene (if NATIVE),
# both within SPEC's tolerance: every channel within 2/255, at least 99.5% of covered pixels
# within 1/255. And the pass must have shaded: the pixels it reports covered, and lit, are the
# pixels VTK's own image of the scene covers, so a pass that leaves the drawing to VTK fails
# here however alike the images are. Where translucent geometry covers more than the opaque
# surfaces do, COVERED_SHARE states the share (in %) of VTK's covered pixels the pass must
# shade at least, and at most all of them.
set(out "${WORK_DIR}/${NAME}.png")
set(native "${WORK_DIR}/${NAME}-native.png")
set(stats "${WORK_DIR}/${NAME}-stats.txt")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(REMOVE "${out}" "${native}" "${stats}")
string(REPLACE "|" ";" arguments "${SCENE_ARGS}")
if(NOT COVERED_SHARE)
  set(COVERED_SHARE 100)
endif()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
    ERROR_VARIABLE error)
  message("${output}${error}")
  if(result)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

run("${TABLESHADE}" render ${arguments} --stats "${stats}" -o "${out}")
set(limits --max 2 --within1 99.5 --background ${BACKGROUND})
run("${TABLESHADE}" render ${arguments} --native -o "${native}")
if(NATIVE)
  message("against VTK's own shading:")
  run("${TABLESHADE}" diff "${out}" "${native}" ${limits})
endif()

# What the pass shaded against what VTK covers.
run("${TABLESHADE}" diff "${out}" "${native}" --background ${BACKGROUND})
if(NOT output MATCHES "covered \\(unlike the background\\): [0-9]+ pixels in A, ([0-9]+) in B")
  message(FATAL_ERROR "tableshade diff printed no covered counts")
endif()
set(vtk_covered ${CMAKE_MATCH_1})
file(STRINGS "${stats}" lines)
foreach(line IN LISTS lines)
  if(line MATCHES "^(covered|lit) ([0-9]+)$")
    set(pass_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  endif()
endforeach()
message("the pass shaded ${pass_covered} pixels, ${pass_lit} lit; VTK's image covers "
  "${vtk_covered}")
if(NOT DEFINED pass_covered OR NOT DEFINED pass_lit)
  message(FATAL_ERROR "no figures in ${stats}")
endif()
math(EXPR least "${vtk_covered} * ${COVERED_SHARE} / 100")
if(vtk_covered LESS 1000 OR pass_covered LESS least OR pass_covered GREATER vtk_covered)
  message(FATAL_ERROR "the pass shaded ${pass_covered} pixels where VTK covers ${vtk_covered} "
    "(at least ${COVERED_SHARE}% expected)")
endif()
# Every surface of these scenes is drawn with lighting; LIT_SHARE (in %) is the share that must
# be lit where some fragments keep VTK's own color (multisampled vertex colors).
if(NOT LIT_SHARE)
  set(LIT_SHARE 100)
endif()
math(EXPR least_lit "${pass_covered} * ${LIT_SHARE} / 100")
if(pass_lit LESS least_lit OR pass_lit GREATER pass_covered OR
    (LIT_SHARE EQUAL 100 AND NOT pass_lit EQUAL pass_covered))
  message(FATAL_ERROR "the pass lit ${pass_lit} of ${pass_covered} covered pixels "
    "(${LIT_SHARE}% expected)")
endif()

if(BASELINE)
  if(NOT EXISTS "${BASELINE}")
    message(FATAL_ERROR "no baseline ${BASELINE}; the new image is ${out}")
  endif()
  message("against the baseline:")
  run("${TABLESHADE}" diff "${out}" "${BASELINE}" ${limits})
endif()
