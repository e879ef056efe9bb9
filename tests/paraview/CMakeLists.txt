# The ParaView plugin's tests: pvbatch (one process, and two MPI ranks), pvpython with a
# pvserver. Label "paraview"; they need an X server (scripts/test.sh runs ctest in xvfb-run).
find_program(TABLESHADE_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
find_program(TABLESHADE_PVPYTHON pvpython HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
find_program(TABLESHADE_PVSERVER pvserver HINTS "${ParaView_PREFIX_PATH}/bin" /usr/bin)
find_program(TABLESHADE_MPIEXEC NAMES mpiexec mpirun)
if(NOT TABLESHADE_PVBATCH)
  message(STATUS "TableShade: pvbatch not found, the ParaView tests are skipped")
  return()
endif()

set(bunny "${PROJECT_SOURCE_DIR}/data/bunny.ply")
set(baselines "${PROJECT_SOURCE_DIR}/data/baselines")
set(work "${CMAKE_CURRENT_BINARY_DIR}")
# The scripts import tableshade_paraview.py from their own directory.
set(python_env "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}" "PYTHONDONTWRITEBYTECODE=1")

add_test(NAME paraview_view
  COMMAND "${TABLESHADE_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/view_test.py"
    --plugin "$<TARGET_FILE:TableShading>" --tableshade "$<TARGET_FILE:tableshade>"
    --bunny "${bunny}" --baselines "${baselines}" --out "${work}/view")
set_tests_properties(paraview_view PROPERTIES LABELS "paraview" TIMEOUT 180
  ENVIRONMENT "${python_env}" FAIL_REGULAR_EXPRESSION "FAILED")

# Issue 26's matrix through ParaView: the table view (As VTK) against the standard Render View.
add_test(NAME paraview_fidelity_matrix
  COMMAND "${TABLESHADE_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/fidelity_matrix.py"
    --plugin "$<TARGET_FILE:TableShading>" --tableshade "$<TARGET_FILE:tableshade>"
    --bunny "${bunny}" --out "${work}/fidelity")
set_tests_properties(paraview_fidelity_matrix PROPERTIES LABELS "paraview;fidelity" TIMEOUT 300
  ENVIRONMENT "${python_env}" FAIL_REGULAR_EXPRESSION "FAILED")

if(TABLESHADE_MPIEXEC)
  add_test(NAME paraview_two_ranks
    COMMAND ${CMAKE_COMMAND} -DPVBATCH=${TABLESHADE_PVBATCH} -DMPIEXEC=${TABLESHADE_MPIEXEC}
      -DTABLESHADE=$<TARGET_FILE:tableshade> -DPLUGIN=$<TARGET_FILE:TableShading>
      -DBUNNY=${bunny} -DBASELINE=${baselines}/paraview_reflection.png
      -DBACKGROUND=0.1,0.12,0.18 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
      -DWORK_DIR=${work}/two-ranks
      -P ${CMAKE_CURRENT_SOURCE_DIR}/ParallelCheck.cmake)
  set_tests_properties(paraview_two_ranks PROPERTIES LABELS "paraview" TIMEOUT 700
    ENVIRONMENT "${python_env}")
else()
  message(STATUS "TableShade: mpiexec not found, paraview_two_ranks is skipped")
endif()

if(TABLESHADE_PVPYTHON AND TABLESHADE_PVSERVER)
  add_test(NAME paraview_client_server
    COMMAND ${CMAKE_COMMAND} -DPVPYTHON=${TABLESHADE_PVPYTHON}
      -DPVSERVER=${TABLESHADE_PVSERVER} -DTABLESHADE=$<TARGET_FILE:tableshade>
      -DPLUGIN=$<TARGET_FILE:TableShading> -DBUNNY=${bunny}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DWORK_DIR=${work}/client-server
      -P ${CMAKE_CURRENT_SOURCE_DIR}/ClientServerCheck.cmake)
  set_tests_properties(paraview_client_server PROPERTIES LABELS "paraview" TIMEOUT 300
    ENVIRONMENT "${python_env}" SKIP_REGULAR_EXPRESSION "TABLESHADE_SKIP")
endif()
