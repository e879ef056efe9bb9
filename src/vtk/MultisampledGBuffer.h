// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the G-buffer of a multisampled target, and the stages that
// take its samples to the CPU and back: its targets and the classification in
// MultisampledGBuffer.cxx, the gather in MultisampledGather.cxx, the composite in
// MultisampledComposite.cxx, their GLSL in MultisampledShaders.cxx.
#ifndef TABLESHADE_MULTISAMPLED_GBUFFER_H
#define TABLESHADE_MULTISAMPLED_GBUFFER_H

#include "ExtraRecordSlots.h"
#include "FrameBuffer.h"
#include "GBufferShaders.h"
#include "PixelRect.h"
#include "ShadedPixels.h"

#include "vtkNew.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkSmartPointer.h"

#include <cstddef>
#include <cstdint>
#include <string>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace tableshade
{
struct PointSprites;
class ShadingKernel;
class SpecularTable;
class TaskRunner;
}

namespace tableshade::rendering
{

/**
 * Under MSAA a fragment shader runs once a pixel and primitive and writes the same words to
 * every sample the primitive covers, so a pixel's samples hold a few distinct surfaces. The
 * geometry draws the G-buffer words into multisampled targets; Classify() writes each pixel's
 * first sample into the pass's single-sampled targets, which are read back and shaded as
 * without MSAA, with the count of its other surfaces in the flags word and a map of which
 * sample shows which surface. Only those other surfaces (the edge pixels') are then gathered
 * into a compact list, read back and shaded (ShadeExtraRecords()), and Composite() writes every
 * sample its own surface's color and depth, so that what VTK draws afterwards and its resolve
 * meet what they meet in its own frame. At most 8 samples (the map has 4 bits a sample).
 */
class MultisampledGBuffer
{
public:
  /// Slots a row of the compact list.
  static constexpr int SlotWidth = 1024;

  MultisampledGBuffer();
  ~MultisampledGBuffer();
  MultisampledGBuffer(const MultisampledGBuffer&) = delete;
  MultisampledGBuffer& operator=(const MultisampledGBuffer&) = delete;

  /// The samples a multisampled G-buffer takes for a target of `samples` in this context: the
  /// same, or 0 where the GL cannot hold that many in integer and depth textures (or more than
  /// 8 are asked).
  static int SupportedSamples(int samples);

  /// Creates the targets on first use, anew when the size, the sample count or the depth
  /// format (a vtkTextureObject one: the target's, which CopyDepth needs, or -1) changes.
  /// `targets` are the pass's single-sampled ones, which Classify() writes. Returns whether
  /// they were (re)allocated; `problem` says why they are incomplete, or stays empty.
  bool Prepare(vtkOpenGLRenderWindow* window, int width, int height, int samples, int depthFormat,
    vtkTextureObject* const targets[TargetCount], std::string& problem);
  int Samples() const { return this->Samples_; }
  /// What the geometry draws into.
  vtkOpenGLFramebufferObject* DrawFramebuffer() const { return this->Multisampled; }
  /// The single-sampled targets after Classify(), bound for reading there.
  vtkOpenGLFramebufferObject* ReadFramebuffer() const { return this->Classified; }

  /// Copies the depth of `framebuffer` (multisampled as the G-buffer, of its depth format, the
  /// G-buffer's viewport at its origin) into the G-buffer's, for a frame whose target keeps
  /// its depth: the surfaces are then drawn against it, as VTK draws them.
  void LoadDepth(vtkOpenGLState* state, unsigned int framebuffer);
  /// Classifies the pixels of `covered` (G-buffer coordinates): binds ReadFramebuffer().
  void Classify(vtkOpenGLRenderWindow* window, const PixelRect& covered, std::uint32_t frameTag,
    bool compareDepthWords);
  /// The edge pixels' slots, filled from the read-back flags.
  ExtraRecordSlots& Slots() { return this->Slots_; }
  /// The most slots the compact list's textures can hold here (GL_MAX_TEXTURE_SIZE rows).
  std::size_t SlotCapacity() const
  {
    return static_cast<std::size_t>(SlotWidth) * static_cast<std::size_t>(this->MaxRows);
  }
  /// Gathers the slots' surfaces on the GPU, reads them back, shades them with `kernel` (as
  /// prepared for the frame, whose table is `table` and point sprites `sprites`) and uploads
  /// their colors. Returns how many pixels whose first sample shows no surface they covered,
  /// and lit.
  ShadedPixels ShadeExtraRecords(vtkOpenGLRenderWindow* window, const ShadingKernel& kernel,
    const SpecularTable& table, const PointSprites& sprites, TaskRunner& runner, bool readDepth);
  /// Writes every sample of `covered` its own surface's color (the first sample's surface's
  /// from the single-sampled `shadedColor`, the others' from the compact list) and depth into
  /// the draw framebuffer, whose viewport is the G-buffer's; samples no surface covers keep
  /// what they hold. With `copyDepth` (the target's depth was cleared, is of the G-buffer's
  /// format, and its viewport starts at its origin) the depth is copied sample for sample, and
  /// where the GL writes sample masks one draw writes each pixel's first surface and one point
  /// a slot the others; otherwise a draw a sample writes color and depth.
  void Composite(vtkOpenGLRenderWindow* window, vtkTextureObject* shadedColor,
    const PixelRect& covered, bool copyDepth);
  /// The last frame's edge pixels: those whose samples do not all show one surface.
  std::size_t LastEdgePixels() const { return this->Slots_.MixedCount(); }
  /// Bytes the last frame read back of the compact list.
  std::size_t LastSlotBytesRead() const { return this->SlotBytesRead; }

  void Release(vtkWindow* window);

private:
  bool PrepareSlotTargets(vtkOpenGLRenderWindow* window, int rows);
  // `code` after the integer outputs' declarations and the SAMPLES constant.
  std::string WithSamples(const char* code) const;
  void ReleaseQuads();
  void CopyDepth(vtkOpenGLState* state, const PixelRect& covered);
  // Whether the GL writes gl_SampleMask (GL 4.0, ARB_sample_shading).
  static bool SampleMasks();
  std::string CompositeCode(bool masked, bool slots) const;
  void SetCompositeInputs(
    vtkShaderProgram* program, vtkTextureObject* shadedColor, const PixelRect& covered);

  int Width = 0;
  int Height = 0;
  int Samples_ = 0;
  int DepthFormat_ = -1;
  int SlotRows = 0; // rows the slot targets hold
  int MaxRows = 0;  // GL_MAX_TEXTURE_SIZE
  // The frame's slots were dropped or cut short, reported once until they are whole again.
  bool ReportedIncomplete = false;
  std::size_t SlotBytesRead = 0;
  ExtraRecordSlots Slots_;
  // The shaded records of the compact list (its own frame tag, 1, which the gather writes).
  FrameBuffer Records{ 16 };

  vtkSmartPointer<vtkTextureObject> SampleTargets[TargetCount];
  vtkSmartPointer<vtkTextureObject> SampleDepth;
  vtkSmartPointer<vtkTextureObject> SampleMap; // R32UI: a sample's surface, 4 bits each
  vtkSmartPointer<vtkOpenGLFramebufferObject> Multisampled;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Classified;
  // The compact list: its slots' pixels and record numbers (uploaded), their gathered words
  // and their shaded colors (uploaded).
  vtkSmartPointer<vtkTextureObject> SlotPixels;
  vtkSmartPointer<vtkTextureObject> SlotRecords;
  vtkSmartPointer<vtkTextureObject> SlotTargets[TargetCount];
  vtkSmartPointer<vtkTextureObject> SlotColors;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Gathered;
  vtkOpenGLQuadHelper* ClassifyQuad = nullptr;
  vtkOpenGLQuadHelper* GatherQuad = nullptr;
  vtkOpenGLQuadHelper* CompositeQuad = nullptr; // a sample at a time
  vtkOpenGLQuadHelper* MaskedQuad = nullptr;    // a pixel's first surface at once
  // The slots' points take their pixel from the list by gl_VertexID: no attribute. Their
  // program belongs to the window's shader cache.
  vtkNew<vtkOpenGLVertexArrayObject> SlotPoints;
  vtkShaderProgram* SlotPointsProgram = nullptr;
  bool MaskedFailed = false; // the sample-mask composite did not compile here
};

} // namespace tableshade::rendering

#endif
