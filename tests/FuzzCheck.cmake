# Builds tests/fuzz with clang and runs the kernel fuzzer for SECONDS over a copy of the
# committed corpus (new inputs it finds go to the copy, not into the source tree).
file(MAKE_DIRECTORY "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
  -DCMAKE_CXX_COMPILER=${CLANG} -DCMAKE_BUILD_TYPE=RelWithDebInfo RESULT_VARIABLE result
  OUTPUT_QUIET)
if(result)
  message(FATAL_ERROR "configuring the fuzzer failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "building the fuzzer failed")
endif()
file(REMOVE_RECURSE "${WORK_DIR}/corpus")
file(COPY "${SOURCE_DIR}/corpus" DESTINATION "${WORK_DIR}")
execute_process(COMMAND "${WORK_DIR}/build/kernel_fuzzer" -max_total_time=${SECONDS}
  -max_len=2048 -timeout=10 "${WORK_DIR}/corpus"
  RESULT_VARIABLE result ERROR_VARIABLE log)
string(REGEX MATCH "Done [0-9]+ runs[^\n]*" summary "${log}")
message("${summary}")
if(result)
  message("${log}")
  message(FATAL_ERROR "the fuzzer found an input that fails (exit ${result})")
endif()
