find_package(benchmark REQUIRED)
add_executable(tableshade_kernel_benchmark KernelBenchmark.cxx)
find_package(hwy REQUIRED)
target_link_libraries(tableshade_kernel_benchmark PRIVATE TableShade::Core hwy::hwy benchmark::benchmark)
