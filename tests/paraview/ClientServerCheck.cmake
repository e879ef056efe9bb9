cmake_minimum_required(VERSION 3.16)
# Runs client_server_test.py (pvpython, which starts and stops its own pvserver) in a private
# network namespace whose only interface is the loopback one: pvserver 5.11 has no option to
# bind to one address, and this way nothing but 127.0.0.1 can reach it. Bounded: the whole
# run is killed after TIMEOUT seconds, and the server dies with its client.
execute_process(COMMAND unshare --net true RESULT_VARIABLE unshare_result
  OUTPUT_QUIET ERROR_QUIET)
if(NOT unshare_result EQUAL 0)
  # Needs CAP_SYS_ADMIN (root); without a private namespace the server would listen on every
  # interface, so the test does not run.
  message("TABLESHADE_SKIP: cannot create a network namespace (unshare --net)")
  return()
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(
  COMMAND unshare --net sh -c "ip link set lo up && exec \"$0\" \"$@\""
    "${PVPYTHON}" --force-offscreen-rendering "${SOURCE_DIR}/client_server_test.py"
    --plugin "${PLUGIN}" --tableshade "${TABLESHADE}" --bunny "${BUNNY}"
    --pvserver "${PVSERVER}" --out "${WORK_DIR}"
  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output
  TIMEOUT 240)
message("${output}")
if(NOT result EQUAL 0 OR NOT output MATCHES "client-server test passed")
  message(FATAL_ERROR "client-server test failed (${result})")
endif()
