// SPDX-License-Identifier: BSD-3-Clause
// The multisampled G-buffer's edge pixels: their other surfaces gathered into the compact list,
// read back, shaded and uploaded (the read-back and shading stages' part).
#include "MultisampledGBuffer.h"

#include "GBufferPacking.h"
#include "GLObjects.h"
#include "MultisampledShaders.h"
#include "PixelRowLayout.h"
#include "ShadingKernel.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <new>
#include <utility>

namespace tableshade::rendering
{

bool MultisampledGBuffer::PrepareSlotTargets(vtkOpenGLRenderWindow* window, int rows)
{
  if (rows <= this->SlotRows && this->Gathered)
  {
    return true;
  }
  int capacity = std::max(this->SlotRows, 1);
  while (capacity < rows)
  {
    capacity *= 2;
  }
  capacity = std::min(capacity, this->MaxRows);
  try
  {
    this->Records.Resize(SlotWidth, capacity);
  }
  catch (const std::bad_alloc&)
  {
    return false;
  }
  const auto allocate = [&](vtkSmartPointer<vtkTextureObject>& texture, bool four)
  {
    if (!texture)
    {
      texture = MakeTexture(window, 0);
      AllocateUnsigned(texture, SlotWidth, capacity, four);
    }
    else
    {
      texture->Resize(SlotWidth, capacity);
    }
  };
  allocate(this->SlotPixels, false);
  allocate(this->SlotRecords, false);
  for (unsigned int i = 0; i < TargetCount; ++i)
  {
    allocate(this->SlotTargets[i], i == SurfaceTarget);
  }
  if (!this->SlotColors)
  {
    this->SlotColors = MakeTexture(window, 0);
    this->SlotColors->Allocate2D(SlotWidth, capacity, 4, VTK_UNSIGNED_CHAR);
  }
  else
  {
    this->SlotColors->Resize(SlotWidth, capacity);
  }
  if (!this->Gathered)
  {
    vtkOpenGLState* state = window->GetState();
    state->PushFramebufferBindings();
    vtkTextureObject* const slotTargets[TargetCount] = { this->SlotTargets[0], this->SlotTargets[1],
      this->SlotTargets[2] };
    this->Gathered = MakeFramebuffer(window, slotTargets, TargetCount, nullptr);
    state->PopFramebufferBindings();
  }
  this->SlotRows = capacity;
  return true;
}

ShadedPixels MultisampledGBuffer::ShadeExtraRecords(vtkOpenGLRenderWindow* window,
  const ShadingKernel& kernel, const SpecularTable& table, const PointSprites& sprites,
  TaskRunner& runner, bool readDepth)
{
  this->SlotBytesRead = 0;
  const int rows = this->Slots_.Rows(SlotWidth);
  if (rows == 0)
  {
    return {};
  }
  vtkShaderProgram* program =
    ReadyQuad(window, this->GatherQuad, [this] { return this->WithSamples(SampleGatherShader); });
  if (program == nullptr || !this->PrepareSlotTargets(window, rows) ||
    !this->Slots_.Pad(SlotWidth, ShadingKernel::RecordPadding))
  {
    // The composite gives the edge pixels' samples their first surface instead.
    this->Slots_.Drop();
  }
  if (!this->Slots_.Complete())
  {
    if (!this->ReportedIncomplete)
    {
      vtkGenericWarningMacro("vtkTableShadingPass: the other surfaces of some edge pixels could "
                             "not be gathered (out of memory, too many for the GL's textures, "
                             "or the gathering did not compile): those samples show the first "
                             "sample's surface.");
      this->ReportedIncomplete = true;
    }
  }
  else
  {
    this->ReportedIncomplete = false;
  }
  if (this->Slots_.Count() == 0)
  {
    return {};
  }
  vtkOpenGLState* state = window->GetState();
  {
    const ScopedRowLayout layout(state, ScopedRowLayout::Upload, SlotWidth);
    for (const auto& upload : { std::make_pair(this->SlotPixels.Get(), this->Slots_.Pixels()),
           std::make_pair(this->SlotRecords.Get(), this->Slots_.Records()) })
    {
      upload.first->Activate();
      glTexSubImage2D(
        GL_TEXTURE_2D, 0, 0, 0, SlotWidth, rows, GL_RED_INTEGER, GL_UNSIGNED_INT, upload.second);
      upload.first->Deactivate();
    }
  }
  state->PushFramebufferBindings();
  this->Gathered->Bind();
  {
    vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
    vtkOpenGLState::ScopedglViewport savedViewport(state);
    vtkOpenGLState::ScopedglScissor savedScissor(state);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglViewport(0, 0, SlotWidth, rows);
    state->vtkglScissor(0, 0, SlotWidth, rows);
    DrawBuffers(TargetCount);
    for (auto& target : this->SampleTargets)
    {
      target->Activate();
    }
    this->SampleMap->Activate();
    this->SlotPixels->Activate();
    this->SlotRecords->Activate();
    program->SetUniformi("surfaceSamples", this->SampleTargets[SurfaceTarget]->GetTextureUnit());
    program->SetUniformi("flagsSamples", this->SampleTargets[FlagsTarget]->GetTextureUnit());
    program->SetUniformi("wordSamples", this->SampleTargets[DepthWordTarget]->GetTextureUnit());
    program->SetUniformi("sampleMap", this->SampleMap->GetTextureUnit());
    program->SetUniformi("slotPixels", this->SlotPixels->GetTextureUnit());
    program->SetUniformi("slotRecords", this->SlotRecords->GetTextureUnit());
    const int size[2] = { SlotWidth, rows };
    program->SetUniform2i("size", size);
    this->GatherQuad->Render();
    this->SlotRecords->Deactivate();
    this->SlotPixels->Deactivate();
    this->SampleMap->Deactivate();
    for (auto& target : this->SampleTargets)
    {
      target->Deactivate();
    }
    this->Gathered->ActivateDrawBuffers(TargetCount);

    // As in the frame's read-back: VTK's record says the surface target, where it ends.
    this->Gathered->ActivateReadBuffer(SurfaceTarget);
    const ScopedRowLayout layout(state, ScopedRowLayout::Read, SlotWidth);
    const auto read = [rows](unsigned int target, GLenum format, std::uint32_t* into)
    {
      glReadBuffer(GL_COLOR_ATTACHMENT0 + target);
      glReadPixels(0, 0, SlotWidth, rows, format, GL_UNSIGNED_INT, into);
    };
    read(FlagsTarget, GL_RED_INTEGER, this->Records.Flags());
    std::size_t words = FrameBuffer::SurfaceWords + 1;
    if (readDepth)
    {
      read(DepthWordTarget, GL_RED_INTEGER, this->Records.Depth());
      ++words;
    }
    read(SurfaceTarget, GL_RGBA_INTEGER, this->Records.Surface());
    this->SlotBytesRead =
      static_cast<std::size_t>(rows) * SlotWidth * words * sizeof(std::uint32_t);
  }
  state->PopFramebufferBindings();

  this->Records.SetSprites(sprites);
  kernel.ShadeRecords(
    this->Records, rows, table, this->Slots_.Pixels(), this->Width, this->Height, runner);
  ShadedPixels firstUncovered;
  for (std::uint32_t slot : this->Slots_.UncoveredFirstSamples())
  {
    const std::uint32_t flags = this->Records.Flags()[slot];
    if ((flags >> packing::FrameTagShift) == this->Records.FrameTag())
    {
      ++firstUncovered.covered;
      firstUncovered.lit += (flags & packing::LitBit) != 0 ? 1 : 0;
    }
  }
  {
    const ScopedRowLayout layout(state, ScopedRowLayout::Upload, SlotWidth);
    this->SlotColors->Activate();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, SlotWidth, rows, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV,
      this->Records.Output());
    this->SlotColors->Deactivate();
  }
  return firstUncovered;
}

} // namespace tableshade::rendering
