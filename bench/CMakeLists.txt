find_package(benchmark REQUIRED)
add_executable(tableshade_kernel_benchmark KernelBenchmark.cxx)
find_package(hwy REQUIRED)
target_link_libraries(tableshade_kernel_benchmark PRIVATE TableShade::Core TableShade::Testing hwy::hwy
  benchmark::benchmark)

if(TARGET TableShade::Rendering)
  add_executable(tableshade_allocation_sources AllocationSources.cxx)
  target_link_libraries(tableshade_allocation_sources PRIVATE TableShade::Rendering
    VTK::FiltersSources VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS tableshade_allocation_sources MODULES VTK::RenderingOpenGL2)
  # backtrace_symbols() names the executable's own frames only when they are exported.
  set_target_properties(tableshade_allocation_sources PROPERTIES ENABLE_EXPORTS ON)
endif()
