# Rendering where the memory runs out: the process's address space is held to 2 GB (prlimit),
# and an 8192x8192 window needs more. The pass must say that it cannot allocate its G-buffer
# and VTK's own shading that memory ran out, each on its last line with exit 2 and no image (the
# pass's on its only line):
# before, the pass drew nothing and the command exited 0, and VTK's image grab aborted.
foreach(mode pass native)
  set(native_flag)
  set(expected "cannot render at 8192x8192: cannot allocate the G-buffer and frame buffer of a 8192x8192 viewport")
  if(mode STREQUAL "native")
    set(native_flag --native)
    set(expected "out of memory")
  endif()
  file(REMOVE "${WORK_DIR}/oom.png")
  execute_process(COMMAND "${PRLIMIT}" --as=2000000000 "${TABLESHADE}" render sphere:1000
      --size 8192x8192 ${native_flag} -o "${WORK_DIR}/oom.png"
    TIMEOUT 120 RESULT_VARIABLE result ERROR_VARIABLE error OUTPUT_QUIET)
  string(STRIP "${error}" error)
  string(REGEX REPLACE "^.*\n" "" last "${error}")
  string(FIND "${last}" "tableshade: ${expected}" at)
  if(NOT result EQUAL 2 OR NOT at EQUAL 0 OR EXISTS "${WORK_DIR}/oom.png")
    message(FATAL_ERROR "${mode} out of memory: exit ${result}, last line '${last}'")
  endif()
  # The pass's error alone: VTK's GL errors on the way are held back.
  if(mode STREQUAL "pass" AND NOT error STREQUAL last)
    message(FATAL_ERROR "pass out of memory: more than its one line: '${error}'")
  endif()
endforeach()
