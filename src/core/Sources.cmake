# The core's sources, relative to this folder: the project and the sanitizer builds
# (tests/longrun, tests/fuzz) build the same list.
set(TABLESHADE_CORE_SOURCES
  CoveredColumns.cxx
  ExtraRecordSlots.cxx
  FrameBuffer.cxx
  GBufferPacking.cxx
  RowGate.cxx
  ShadeSpan.cxx
  ShadingKernel.cxx
  SpecularTable.cxx
  TaskRunner.cxx)
