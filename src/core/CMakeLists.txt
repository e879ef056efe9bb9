# TableShade::Core: the VTK-free part (table, frame buffer, kernel).
include(${CMAKE_CURRENT_SOURCE_DIR}/Sources.cmake)
add_library(TableShadeCore ${TABLESHADE_CORE_SOURCES})
add_library(TableShade::Core ALIAS TableShadeCore)
set_target_properties(TableShadeCore PROPERTIES
  EXPORT_NAME Core
  OUTPUT_NAME tableshade-core
  POSITION_INDEPENDENT_CODE ON)
# In the build tree this folder holds the private headers too (SpanInputs.h, ShadeSpan-inl.h,
# ExtraRecordSlots.h), which the render module and the testing library include; only the
# public ones below are installed.
target_include_directories(TableShadeCore PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tableshade>)
find_package(Threads REQUIRED)
find_package(hwy REQUIRED)
target_link_libraries(TableShadeCore PUBLIC glm::glm Threads::Threads PRIVATE hwy::hwy)
target_compile_options(TableShadeCore PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)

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
  PointSprites.h
  RowGate.h
  ShadedPixels.h
  ShadingKernel.h
  ShadingSettings.h
  SpecularTable.h
  TaskRunner.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tableshade)
