# TableShade::Testing: what only the tests and the benchmarks use, kept out of the installed core.
# The double-precision reference, a G-buffer scene without a GPU, and the kernel with pow-based
# s^n to measure the table against (built from the core's private kernel body, ShadeSpan-inl.h).
# A static library of the build only: never installed.
add_library(TableShadeTesting STATIC
  CompilerPowf.cxx
  PowerSources.cxx
  ReferenceShading.cxx
  SyntheticScene.cxx)
add_library(TableShade::Testing ALIAS TableShadeTesting)
target_include_directories(TableShadeTesting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(hwy REQUIRED)
target_link_libraries(TableShadeTesting PUBLIC TableShade::Core PRIVATE hwy::hwy)
set_target_properties(TableShadeTesting PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(TableShadeTesting PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

# The benchmarks' "compiler's vectorised powf": only this file, never the kernel, is built with
# -ffast-math, the flag that lets GCC call glibc's libmvec for powf.
set_source_files_properties(CompilerPowf.cxx PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffast-math>")
