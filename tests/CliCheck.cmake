# The command line: no arguments writes the default PNG and prints its path; bad flags fail
# with a one-line error and leave no file behind.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND "${TABLESHADE}" WORKING_DIRECTORY "${WORK_DIR}"
  RESULT_VARIABLE result OUTPUT_VARIABLE printed OUTPUT_STRIP_TRAILING_WHITESPACE)
if(result OR NOT EXISTS "${printed}" OR NOT printed STREQUAL "${WORK_DIR}/tableshade-default.png")
  message(FATAL_ERROR "default run: exit ${result}, printed '${printed}'")
endif()
foreach(bad "--size;0x10" "--size;banana" "--threads;-1" "--bogus" "-o")
  execute_process(COMMAND "${TABLESHADE}" ${bad} -o "${WORK_DIR}/bad.png"
    RESULT_VARIABLE result ERROR_VARIABLE error)
  if(NOT result OR EXISTS "${WORK_DIR}/bad.png" OR NOT error MATCHES "^tableshade: ")
    message(FATAL_ERROR "'${bad}' should fail cleanly: exit ${result}, '${error}'")
  endif()
endforeach()
execute_process(COMMAND "${TABLESHADE}" -o "${WORK_DIR}/no/such/dir/x.png"
  RESULT_VARIABLE result ERROR_VARIABLE error)
if(NOT result OR NOT error MATCHES "cannot write")
  message(FATAL_ERROR "unwritable output should fail: exit ${result}, '${error}'")
endif()
