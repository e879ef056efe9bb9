cmake_minimum_required(VERSION 3.16)
# C as well as C++: VTK's own config may look for MPI::MPI_C.
project(TableShade VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build shared libraries (a ParaView plugin needs them)" ON)
option(TABLESHADE_BUILD_VTK "Build the VTK module and the command-line renderer" ON)
option(TABLESHADE_BUILD_PLUGIN "Build the ParaView plugin (needs ParaView)" ON)
option(TABLESHADE_BUILD_TESTING "Build the tests" ON)
option(TABLESHADE_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
include(CMakePackageConfigHelpers)

find_package(glm REQUIRED)

add_subdirectory(src/core)

# One VTK for everything: ParaView's bundled VTK when the plugin is wanted and ParaView is
# there, otherwise any VTK >= 9.1 (VTK_DIR picks which).
set(TABLESHADE_HAVE_PARAVIEW OFF)
if(TABLESHADE_BUILD_VTK)
  if(TABLESHADE_BUILD_PLUGIN)
    find_package(ParaView 5.11 QUIET)
    if(ParaView_FOUND)
      set(TABLESHADE_HAVE_PARAVIEW ON)
    else()
      message(STATUS "TableShade: ParaView not found, the plugin is skipped "
                     "(set ParaView_DIR, or TABLESHADE_BUILD_PLUGIN=OFF to silence this)")
    endif()
  endif()
  if(NOT TABLESHADE_HAVE_PARAVIEW)
    find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMath
      FiltersCore FiltersGeometry FiltersSources IOGeometry IOImage IOLegacy IOPLY IOXML
      RenderingCore RenderingOpenGL2 glew)
  endif()
  message(STATUS "TableShade: VTK ${VTK_VERSION} from ${VTK_DIR}")
  # The pass is a module of VTK's module system (src/vtk/vtk.module), built and, where VTK has
  # Python, wrapped as VTK builds its own (Examples/Modules/Wrapping).
  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/src/vtk/vtk.module"
    REQUEST_MODULES TableShade::Rendering
    PROVIDES_MODULES tableshade_modules
    ENABLE_TESTS OFF)
  vtk_module_build(
    MODULES ${tableshade_modules}
    INSTALL_EXPORT TableShadeTargets
    ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/tableshade"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TableShade"
    LICENSE_DESTINATION "${CMAKE_INSTALL_DATADIR}/licenses/TableShade"
    HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/TableShade"
    ENABLE_WRAPPING ON
    VERSION "${PROJECT_VERSION}"
    SOVERSION "0")
  include(cmake/TableShadePython.cmake)
  # Mesh reading (TableShade::MeshIO), a static library of the build that the command links.
  add_subdirectory(src/mesh)
  add_subdirectory(src/cli)
  if(TABLESHADE_HAVE_PARAVIEW)
    # The ParaView plugin: a render view around the same pass (TableShade::Rendering).
    add_subdirectory(plugin)
  endif()
endif()

# What only the tests and the benchmarks use (TableShade::Testing), never installed.
if(TABLESHADE_BUILD_TESTING OR TABLESHADE_BUILD_BENCHMARKS)
  add_subdirectory(src/testing)
endif()

if(TABLESHADE_BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TABLESHADE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The CMake package: find_package(TableShade) gives TableShade::Core (and, once built,
# TableShade::Rendering).
install(EXPORT TableShadeTargets
  NAMESPACE TableShade::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TableShade)
configure_package_config_file(cmake/TableShadeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/TableShadeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TableShade)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TableShadeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/TableShadeConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/TableShadeConfigVersion.cmake
  cmake/TableShadeImageTest.cmake
  cmake/TableShadeImageCheck.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/TableShade)
