# The rendering module's sources, relative to this folder: the project and the sanitizer long
# run (tests/longrun) build the same list.
set(TABLESHADE_RENDERING_SOURCES
  vtkTableShadingPass.cxx
  CompositeStage.cxx
  DrawTarget.cxx
  GBufferShaders.cxx
  GBufferStage.cxx
  GBufferTargets.cxx
  GLObjects.cxx
  MultisampledComposite.cxx
  MultisampledGBuffer.cxx
  MultisampledGather.cxx
  MultisampledShaders.cxx
  PassNesting.cxx
  PixelRowLayout.cxx
  ProjectedBounds.cxx
  PropBoundsCache.cxx
  ReadBackStage.cxx
  RenderSteps.cxx
  SMPTaskRunner.cxx
  ShadingStage.cxx
  WindowColorBands.cxx)
