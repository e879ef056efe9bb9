cmake_minimum_required(VERSION 3.16)
# The table-shading view on two MPI ranks (mpiexec ... pvbatch --mpi, IceT compositing) against
# the same scene on one rank: within SPEC's tolerance (every channel within 2/255, at least
# 99.5% of covered pixels within 1/255), both also against the committed baseline; and the
# ProcessId coloring shows that the two ranks did hold different pieces.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(script "${SOURCE_DIR}/parallel_test.py")
set(script_args --plugin "${PLUGIN}" --bunny "${BUNNY}" --out "${WORK_DIR}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
    ERROR_VARIABLE output TIMEOUT 180)
  message("${output}")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

# Debian's pvbatch 5.11 (Open MPI, Xvfb, llvmpipe) on this machine now and then hangs in its
# first IceT render (rank 0 in MPI_Comm_dup for the IceT context, rank 1 still waiting for the
# render's RMI; seen with ParaView's standard RenderView as well), or loses its X connection
# while it probes OpenGL at start-up, before any view exists ("bad X server connection"). A run
# that hangs (bounded by `timeout`) or loses its display is tried again, up to four times; any
# other failure fails the test at once.
function(run_pvbatch)
  foreach(attempt RANGE 1 4)
    execute_process(COMMAND timeout --kill-after=10 60 ${ARGN}
      RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output TIMEOUT 90)
    message("${output}")
    if(result EQUAL 0)
      set(output "${output}" PARENT_SCOPE)
      return()
    endif()
    if(attempt LESS 4 AND (result EQUAL 124 OR result STREQUAL "Process terminated due to timeout"
        OR output MATCHES "bad X server connection"))
      message("attempt ${attempt} hung or lost its display (${result}); again")
    else()
      message(FATAL_ERROR "failed (${result}): ${ARGN}")
    endif()
  endforeach()
endfunction()

run_pvbatch("${PVBATCH}" "${script}" ${script_args} --prefix one)
run_pvbatch("${MPIEXEC}" --allow-run-as-root --oversubscribe -np 2
  "${PVBATCH}" --mpi "${script}" ${script_args} --prefix two)
if(NOT output MATCHES "ranks: 2")
  message(FATAL_ERROR "mpiexec did not give pvbatch two ranks")
endif()

set(limits --max 2 --within1 99.5 --background ${BACKGROUND})
message("two ranks against one rank:")
run("${TABLESHADE}" diff "${WORK_DIR}/two_elevation.png" "${WORK_DIR}/one_elevation.png" ${limits})
message("two ranks against the baseline:")
run("${TABLESHADE}" diff "${WORK_DIR}/two_elevation.png" "${BASELINE}" ${limits})
message("one rank against the baseline:")
run("${TABLESHADE}" diff "${WORK_DIR}/one_elevation.png" "${BASELINE}" ${limits})
# With MultiSamples 4, ParaView 5.11's own Render View on two ranks gives its single-sampled
# image, byte for byte (IceT composites frames it renders without them; measured here: 0/255,
# where one rank's multisampled image differs from it by 76/255 at the edges). The pass does
# as the view does; on one rank it antialiases, as the view does.
message("two ranks multisampled against two ranks single-sampled:")
run("${TABLESHADE}" diff "${WORK_DIR}/two_msaa_elevation.png" "${WORK_DIR}/two_elevation.png"
  --max 0 --background ${BACKGROUND})
message("one rank multisampled against single-sampled (the edges change):")
execute_process(COMMAND "${TABLESHADE}" diff "${WORK_DIR}/one_msaa_elevation.png"
  "${WORK_DIR}/one_elevation.png" --max 10 RESULT_VARIABLE antialiased OUTPUT_VARIABLE output
  ERROR_VARIABLE output)
message("${output}")
if(NOT antialiased EQUAL 1)
  message(FATAL_ERROR "one rank's multisampled image is not antialiased")
endif()

# One rank owns every point (one color); two ranks split the bunny (two colors).
execute_process(COMMAND "${TABLESHADE}" diff "${WORK_DIR}/two_processid.png"
  "${WORK_DIR}/one_processid.png" --background ${BACKGROUND}
  OUTPUT_VARIABLE output ERROR_VARIABLE output TIMEOUT 60)
message("ProcessId coloring, two ranks against one: ${output}")
if(NOT output MATCHES "max difference ([0-9]+)/255" OR CMAKE_MATCH_1 LESS 50)
  message(FATAL_ERROR "the ProcessId image does not show the split")
endif()
