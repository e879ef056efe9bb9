# The mesh reading library's sources, relative to this folder: the project and the sanitizer
# build (tests/longrun) build the same list.
set(TABLESHADE_MESH_SOURCES
  CellShapes.cxx
  ChildProcessRead.cxx
  DeclaredCounts.cxx
  DescriptorIo.cxx
  InputFile.cxx
  MeshReader.cxx
  ObjCheck.cxx
  PlyCheck.cxx
  PolyDataStream.cxx
  PrintableText.cxx
  VtkMessages.cxx)
