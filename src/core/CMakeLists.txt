# TableShade::Core: the VTK-free part (table, frame buffer, kernel).
add_library(TableShadeCore
  CompilerPowf.cxx
  CoveredColumns.cxx
  ExtraRecordSlots.cxx
  FrameBuffer.cxx
  GBufferPacking.cxx
  ReferenceShading.cxx
  RowGate.cxx
  ShadeSpan.cxx
  ShadingKernel.cxx
  SpecularTable.cxx
  SyntheticScene.cxx
  TaskRunner.cxx)
add_library(TableShade::Core ALIAS TableShadeCore)
set_target_properties(TableShadeCore PROPERTIES
  EXPORT_NAME Core
  OUTPUT_NAME tableshade-core
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(TableShadeCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tableshade>)
find_package(Threads REQUIRED)
find_package(hwy REQUIRED)
target_link_libraries(TableShadeCore PUBLIC glm::glm Threads::Threads PRIVATE hwy::hwy)
target_compile_options(TableShadeCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

# The benchmarks' "compiler's vectorised powf": only this file, never the kernel, is built with
# -ffast-math, the flag that lets GCC call glibc's libmvec for powf.
set_source_files_properties(CompilerPowf.cxx PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffast-math>")

install(TARGETS TableShadeCore EXPORT TableShadeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES
  CoveredColumns.h
  FrameBuffer.h
  GBufferPacking.h
  Light.h
  LinearImage.h
  PixelRect.h
  ReferenceShading.h
  RowGate.h
  ShadedPixels.h
  ShadingKernel.h
  ShadingSettings.h
  SpanInputs.h
  SpecularTable.h
  SyntheticScene.h
  TaskRunner.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tableshade)
