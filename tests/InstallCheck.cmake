# Installs the build into a fresh prefix and builds tests/consumer against it.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
  RESULT_VARIABLE result OUTPUT_QUIET)
if(result)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/consumer"
  "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "find_package(TableShade) from the installed prefix failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/consumer" RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "building against the installed TableShade failed")
endif()
foreach(program consumer consumer_vtk)
  if(EXISTS "${WORK_DIR}/consumer/${program}")
    execute_process(COMMAND "${WORK_DIR}/consumer/${program}" RESULT_VARIABLE result)
    if(result)
      message(FATAL_ERROR "${program} failed: ${result}")
    endif()
  endif()
endforeach()
# The Python package from the prefix, where the build wrapped one: a Python user's import.
if(PYTHON_DESTINATION)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env
    "PYTHONPATH=${WORK_DIR}/prefix/${PYTHON_DESTINATION}" PYTHONDONTWRITEBYTECODE=1
    /usr/bin/python3 -c
    "from tableshade import vtkTableShadingPass; p = vtkTableShadingPass(); assert p.GetTableResolution() == 1024; print(p.GetClassName(), 'from', __import__('tableshade').__file__)"
    RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  message("${output}")
  if(result OR NOT output MATCHES "vtkTableShadingPass from ${WORK_DIR}/prefix/")
    message(FATAL_ERROR "importing tableshade from the installed prefix failed: ${result}")
  endif()
endif()
