# The kernel fuzzer, built on its own with clang (libFuzzer, AddressSanitizer, UBSan) from the
# core's sources. tests/FuzzCheck.cmake configures, builds and runs it for a bounded time.
cmake_minimum_required(VERSION 3.16)
project(TableShadeFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(glm REQUIRED)
find_package(hwy REQUIRED)
set(core ${CMAKE_CURRENT_SOURCE_DIR}/../../src/core)
include(${core}/Sources.cmake)
list(TRANSFORM TABLESHADE_CORE_SOURCES PREPEND ${core}/)
add_executable(kernel_fuzzer KernelFuzzer.cxx ${TABLESHADE_CORE_SOURCES})
target_include_directories(kernel_fuzzer PRIVATE ${core})
# One Highway target (this CPU's) keeps the instrumented build short; the default build
# compiles and dispatches them all.
target_compile_definitions(kernel_fuzzer PRIVATE HWY_COMPILE_ONLY_STATIC=1)
target_compile_options(kernel_fuzzer PRIVATE -O1 -g -march=native
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(kernel_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(kernel_fuzzer PRIVATE glm::glm hwy::hwy)
# clang 14 crashes (salvageDebugInfo, AVX-512 instruction selection) on the kernel with full
# debug information; line tables are enough for the fuzzer's stack traces.
set_source_files_properties(${core}/ShadeSpan.cxx PROPERTIES COMPILE_OPTIONS -gline-tables-only)
