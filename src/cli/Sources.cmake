# The command line's sources, relative to this folder: the project and the sanitizer build
# (tests/longrun) build the same list.
set(TABLESHADE_CLI_SOURCES
  main.cxx
  Arguments.cxx
  CellShapes.cxx
  ChildProcessRead.cxx
  DeclaredCounts.cxx
  DescriptorIo.cxx
  DiffPictures.cxx
  DisplayCheck.cxx
  ImageDiff.cxx
  InputFile.cxx
  MeshReader.cxx
  ObjCheck.cxx
  OutputFile.cxx
  PlyCheck.cxx
  PngCheck.cxx
  PrintableText.cxx
  PolyDataStream.cxx
  RenderCommand.cxx
  ReportCommand.cxx
  RgbImage.cxx
  VtkMessages.cxx)
