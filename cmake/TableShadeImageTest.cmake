# tableshade_add_image_test: a regression-image test for a project's CTest suite, brought by
# find_package(TableShade).
#
#   tableshade_add_image_test(NAME <test> BASELINE <png>
#     [MESH <file> [OPTIONS <tableshade render options>...]]
#     [COMMAND <command> <args>...]     # any command that writes the PNG named @OUTPUT@
#     [MAX <1/255 units, default 2>] [WITHIN1 <percent, default 99.5>]
#     [BACKGROUND <r,g,b in 0..1>])     # leaves pixels of this color in both out of the count
#
# The test renders MESH with the table-shading pass (`tableshade render MESH OPTIONS`), or runs
# COMMAND, into <build dir>/tableshade-images/<test>/<test>.png, and compares it with BASELINE
# and its alternatives BASELINE_1.png, BASELINE_2.png, ... (VTK's convention): it passes when
# one is within MAX and WITHIN1. When none is, it leaves the image, a heatmap and a side-by-side
# picture there and prints their paths. A baseline is written only on purpose:
# `TABLESHADE_WRITE_BASELINES=1 ctest -R <test>` copies the new image over BASELINE.
set(_tableshade_image_check "${CMAKE_CURRENT_LIST_DIR}/TableShadeImageCheck.cmake")

function(tableshade_add_image_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;BASELINE;MESH;MAX;WITHIN1;BACKGROUND"
    "OPTIONS;COMMAND")
  if(NOT arg_NAME OR NOT arg_BASELINE)
    message(FATAL_ERROR "tableshade_add_image_test needs NAME and BASELINE")
  endif()
  if((arg_MESH AND arg_COMMAND) OR (NOT arg_MESH AND NOT arg_COMMAND))
    message(FATAL_ERROR "tableshade_add_image_test(${arg_NAME}): give MESH or COMMAND, one of them")
  endif()
  if(NOT TARGET TableShade::tableshade)
    message(FATAL_ERROR "tableshade_add_image_test needs the tableshade program "
                        "(TableShade built with TABLESHADE_BUILD_VTK)")
  endif()
  if(arg_MESH)
    set(arg_COMMAND $<TARGET_FILE:TableShade::tableshade> render ${arg_MESH} ${arg_OPTIONS}
      -o @OUTPUT@)
  endif()
  foreach(setting MAX WITHIN1)
    if(NOT DEFINED arg_${setting})
      set(arg_${setting} "")
    endif()
  endforeach()
  string(REPLACE ";" "|" command "${arg_COMMAND}")
  get_filename_component(baseline "${arg_BASELINE}" ABSOLUTE)
  add_test(NAME ${arg_NAME}
    COMMAND ${CMAKE_COMMAND} -DTABLESHADE=$<TARGET_FILE:TableShade::tableshade>
      "-DRUN=${command}" -DBASELINE=${baseline} -DNAME=${arg_NAME}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tableshade-images/${arg_NAME}
      "-DMAX=${arg_MAX}" "-DWITHIN1=${arg_WITHIN1}" "-DBACKGROUND=${arg_BACKGROUND}"
      -P ${_tableshade_image_check})
endfunction()
