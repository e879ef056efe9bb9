// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the pass's first stage, the ambient pass and the G-buffer
// in one draw of the geometry.
#ifndef TABLESHADE_GBUFFER_STAGE_H
#define TABLESHADE_GBUFFER_STAGE_H

#include "DrawTarget.h"
#include "GBufferTargets.h"
#include "MultisampledGBuffer.h"
#include "PixelRect.h"
#include "PropBoundsCache.h"

#include "vtkTimeStamp.h"
#include "vtkType.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <string>
#include <vector>

class vtkAbstractMapper;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLState;
class vtkProp;
class vtkProperty;
class vtkRenderState;
class vtkRenderWindow;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace tableshade
{
class FrameBuffer;
class SpecularTable;
}

namespace tableshade::rendering
{

/// The G-buffer stage: which props the G-buffer draws, its targets (single-sampled, or
/// multisampled for a multisampled window), their clears, the shader hooks through which the
/// mappers write it, and the rectangle the props can cover. The geometry itself is drawn by the
/// pass between BeginDraw() and EndDraw(), inside its own PreRender() and PostRender().
class GBufferStage
{
public:
  ///@{
  /// Before the draw. PrepareTargets() makes or resizes the single-sampled targets (the window's
  /// depth format where a copy can use it: windowDepth >= 0); once the CPU frame buffer is
  /// sized too, PrepareDepthAndSamples() attaches the depth the G-buffer draws against (the
  /// target's own where `sharedDepth`, else its own) and prepares the multisampled G-buffer
  /// for a multisampled target. Each returns why its targets could not be had, or "".
  std::string PrepareTargets(vtkOpenGLRenderWindow* window, int width, int height, int windowDepth);
  std::string PrepareDepthAndSamples(vtkOpenGLRenderWindow* window, const WindowTarget& target,
    int width, int height, vtkTextureObject* sharedDepth);
  void SortProps(const vtkRenderState* s);
  bool NextFrameClearsFlags(tableshade::FrameBuffer& frame);
  void ChooseAlphaTest(const vtkRenderState* s, bool ownSteps);
  void ChooseSampleDepth(vtkRenderer* renderer, vtkRenderWindow* window, const WindowTarget& target,
    const Viewport& viewport);
  /// Whether the draw writes the depth-word target: whenever the shading reads the depth words.
  void SetDrawsDepthWords(bool draws) { this->DrawsDepthWords_ = draws; }
  /// Whether this frame matches VTK's own shading (the pass's As VTK): then, where VTK's result
  /// for a material is undefined (VTK 9.1 at SpecularPower 0), the material keeps VTK's color.
  void SetMatchesVtk(bool matches) { this->MatchesVtk = matches; }
  ///@}

  ///@{
  /// The draw. LoadTargetDepth() starts a multisampled G-buffer from the target's kept depth
  /// (ChooseSampleDepth). BeginDraw() binds the G-buffer width x height from its origin,
  /// clears what needs clearing, and fills `gbufferState` with the G-buffer's props and
  /// framebuffer; EndDraw() waits for the draw and gives `frame` the point sprites drawn.
  /// FindCovered() then takes the props' rectangle and Classify() the multisampled G-buffer's
  /// samples.
  void LoadTargetDepth(vtkOpenGLState* state, const WindowTarget& target);
  void BeginDraw(const vtkRenderState* s, vtkRenderState& gbufferState, int width, int height,
    bool clearDepth, bool clearFlags);
  void EndDraw(tableshade::FrameBuffer& frame);
  const tableshade::PixelRect& FindCovered(const glm::mat4& worldToDisplay, int width, int height);
  void Classify(vtkOpenGLRenderWindow* window, std::uint32_t frameTag);
  ///@}

  ///@{
  /// The pass's shader hooks: the polygonal mappers' shaders marked before VTK's substitutions
  /// and rewritten after them to write the G-buffer, and the uniforms and draw buffers of each
  /// draw (the table rows of `frame`'s table).
  void MarkShaders(std::string& fragmentShader, vtkAbstractMapper* mapper) const;
  void WriteShaders(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) const;
  void SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    tableshade::FrameBuffer& frame);
  /// Changes when the mappers must rebuild their shaders (the alpha test dropped or kept).
  vtkMTimeType ShaderStageMTime() const { return this->ShaderStage.GetMTime(); }
  ///@}

  void Release(vtkWindow* w);

  const GBufferTargets& Targets() const { return this->Targets_; }
  MultisampledGBuffer& Multisampled() { return this->Multisampled_; }
  /// The samples of this frame's G-buffer: 0 single-sampled.
  int Samples() const { return this->Samples_; }
  bool LoadsSampleDepth() const { return this->LoadSampleDepth; }
  /// Whether the multisampled composite copies the G-buffer's depth back (ChooseSampleDepth).
  bool CopiesSampleDepth() const { return this->CopySampleDepth; }
  bool DrawsDepthWords() const { return this->DrawsDepthWords_; }
  /// The part of the viewport the props can cover (FindCovered): only it is read back, shaded
  /// and composited.
  const tableshade::PixelRect& Covered() const { return this->Covered_; }
  /// The props the G-buffer leaves to VTK: the skyboxes; annotation props, such as axes and 3D
  /// text, which draw lines and blended text with shaders of their own.
  const std::vector<vtkProp*>& Skyboxes() const { return this->Skyboxes_; }
  const std::vector<vtkProp*>& DrawnByVtk() const { return this->DrawnByVtk_; }
  /// The framebuffer this frame's geometry draws into, and the one its single-sampled words are
  /// read back from.
  vtkOpenGLFramebufferObject* DrawFramebuffer() const;
  vtkOpenGLFramebufferObject* ReadFramebuffer() const;

private:
  void PrepareSamples(vtkOpenGLRenderWindow* window, const WindowTarget& target, int width,
    int height, std::string& problem);
  // The row field of `property`'s specular power in `table`: the row + 1; -1 where the material
  // keeps VTK's own color.
  int RowField(vtkProperty* property, tableshade::SpecularTable& table) const;
  // The class of this frame's point sprites drawn `pointSize` pixels wide, assigned on first
  // use; -1 where the frame's row fields cannot hold one (GBufferPacking.h): those sprites
  // keep VTK's own color.
  int SpriteClass(float pointSize, const tableshade::SpecularTable& table);

  GBufferTargets Targets_;
  // The G-buffer of a multisampled target, drawn in this frame when Samples_ > 0.
  MultisampledGBuffer Multisampled_;
  int Samples_ = 0;
  // This frame's: whether the multisampled G-buffer's depth starts as the target's (which was
  // not cleared), and whether the composite copies it back.
  bool LoadSampleDepth = false;
  bool CopySampleDepth = false;
  // The sample count last found unsupported, reported once.
  int UnsupportedSamples = 0;
  // This frame's props that the G-buffer draws (the render state's, less those left to VTK).
  std::vector<vtkProp*> Props;
  std::vector<vtkProp*> Skyboxes_;
  std::vector<vtkProp*> DrawnByVtk_;
  tableshade::PixelRect Covered_;
  PropBoundsCache BoundsOfProps;
  // False until the flags target has been cleared since it was (re)allocated.
  bool FlagsCleared = false;
  bool DrawsDepthWords_ = true;
  // This frame's: whether it matches VTK's own shading (SetMatchesVtk).
  bool MatchesVtk = false;
  // Whether the shaders built now may drop VTK's alpha test: only for the pass's own opaque
  // step, while no actor (assembly parts included) is forced opaque. ShaderStage changes with
  // it, so that the mappers rebuild their shaders.
  bool DropAlphaTest = false;
  vtkTimeStamp ShaderStage;
  // This frame's point sprite classes (radius in pixels by class), assigned as sprite actors
  // draw; whether the frame's rows leave room for the classes in the row fields.
  tableshade::PointSprites Sprites;
  bool SpritesFit = false;
};

} // namespace tableshade::rendering

#endif
