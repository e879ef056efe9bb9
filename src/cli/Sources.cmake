# The command line's sources, relative to this folder: the project and the sanitizer build
# (tests/longrun) build the same list. Mesh reading is src/mesh's (TableShade::MeshIO).
set(TABLESHADE_CLI_SOURCES
  main.cxx
  Arguments.cxx
  DiffPictures.cxx
  DisplayCheck.cxx
  ImageDiff.cxx
  OutputFile.cxx
  PngCheck.cxx
  RenderCommand.cxx
  ReportCommand.cxx
  RgbImage.cxx)
