# The Python wrapping of TableShade::Rendering: the package `tableshade` (import
# vtkTableShadingPass from it), beside the VTK it was built against. Only where that VTK has
# Python (ParaView's does, with python3-paraview; Debian's VTK 9.1 does with python3-vtk9).
option(TABLESHADE_WRAP_PYTHON "Wrap the pass for Python" ON)
if(NOT TABLESHADE_WRAP_PYTHON)
  return()
endif()
if(NOT TARGET VTK::WrappingPythonCore)
  find_package(VTK QUIET COMPONENTS WrappingPythonCore Python)
endif()
if(NOT TARGET VTK::WrappingPythonCore)
  message(STATUS "TableShade: this VTK has no Python wrapping, the Python module is skipped")
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
vtk_module_python_default_destination(TABLESHADE_PYTHON_DESTINATION)
vtk_module_wrap_python(
  MODULES ${tableshade_modules}
  TARGET TableShade::Python
  PYTHON_PACKAGE tableshade
  MODULE_DESTINATION "${TABLESHADE_PYTHON_DESTINATION}"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TableShade"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_EXPORT TableShadePython
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)
# The package: its classes at the top, as `from tableshade import vtkTableShadingPass`.
set(init "${CMAKE_BINARY_DIR}/${TABLESHADE_PYTHON_DESTINATION}/tableshade/__init__.py")
file(WRITE "${init}" "\"\"\"TableShade: the table-shading render pass for VTK.\"\"\"\n"
  "from .vtkTableShadeRendering import *  # noqa: F401,F403\n")
install(FILES "${init}" DESTINATION "${TABLESHADE_PYTHON_DESTINATION}/tableshade")
set(TABLESHADE_PYTHONPATH "${CMAKE_BINARY_DIR}/${TABLESHADE_PYTHON_DESTINATION}")
message(STATUS "TableShade: Python package in ${TABLESHADE_PYTHONPATH}")
