// SPDX-License-Identifier: BSD-3-Clause
#include "ReadBackStage.h"

#include "CoveredColumns.h"
#include "FrameBuffer.h"
#include "GBufferShaders.h"
#include "GBufferStage.h"
#include "PixelRowLayout.h"
#include "ShadingKernel.h"
#include "WindowColorBands.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtk_glew.h"

#include <algorithm>

namespace tableshade::rendering
{
namespace
{
// How many bands the G-buffer is read back in at most, each shaded while the next is read: more
// bands overlap more of the reading with the shading, but each costs 4 to 9 GL calls (the
// window's color and the depth are read only when needed).
constexpr int MaximumBands = 16;
} // namespace

void ReadBackStage::SetWindowColor(bool read, const WindowTarget& window, int originX, int originY)
{
  this->ReadWindowColor = read;
  this->Window = window;
  this->WindowOrigin[0] = originX;
  this->WindowOrigin[1] = originY;
}

void ReadBackStage::Begin(
  GBufferStage& gbuffer, tableshade::FrameBuffer& frame, const tableshade::ShadingKernel& kernel)
{
  this->Source = &gbuffer;
  this->Frame = &frame;
  this->Kernel = &kernel;
}

void ReadBackStage::ReadBands(void* context, int)
{
  static_cast<ReadBackStage*>(context)->Read();
}

// The flags of the whole band, then the surface words (and the depth words, when the shading
// reads them) between the band's covered columns.
void ReadBackStage::Read()
{
  GBufferStage& gbuffer = *this->Source;
  tableshade::FrameBuffer& frame = *this->Frame;
  MultisampledGBuffer& multisampled = gbuffer.Multisampled();
  const int samples = gbuffer.Samples();
  const int width = gbuffer.Targets().Width();
  multisampled.Slots().Clear(samples, multisampled.SlotCapacity());
  this->BytesRead_ = 0;
  const tableshade::PixelRect& r = gbuffer.Covered();
  if (!r.Empty())
  {
    const ScopedRowLayout layout(
      gbuffer.Targets().Framebuffer()->GetContext()->GetState(), ScopedRowLayout::Read, width);
    // Within the bands the read buffer changes by glReadBuffer itself and ends as this call
    // set it, so VTK's record of it (the state's and the framebuffer's) stays true without a
    // state call per band: VTK builds that check the state after every call allocate in each.
    gbuffer.ReadFramebuffer()->ActivateReadBuffer(SurfaceTarget);
    const WindowColorBands windowColor(
      this->ReadWindowColor, this->Window, this->WindowOrigin[0], this->WindowOrigin[1]);
    const bool readDepth = this->Kernel->ReadsDepth();
    constexpr int Task = tableshade::ShadingKernel::RowsPerTask;
    const int tasks = (r.height + Task - 1) / Task;
    const int bandRows = Task * ((tasks + MaximumBands - 1) / MaximumBands);
    // An integer target's pixels of `part` into `plane`, `words` a pixel; it stays the read
    // buffer.
    const auto readTarget = [this, width](unsigned int target, const tableshade::PixelRect& part,
                              GLenum format, std::size_t words, std::uint32_t* plane)
    {
      glReadBuffer(GL_COLOR_ATTACHMENT0 + target);
      if (!part.Empty())
      {
        this->BytesRead_ += static_cast<std::size_t>(part.Area()) * words * sizeof(std::uint32_t);
        const std::size_t first = static_cast<std::size_t>(part.y) * width + part.x;
        glReadPixels(
          part.x, part.y, part.width, part.height, format, GL_UNSIGNED_INT, plane + words * first);
      }
    };
    for (int y = r.y; y < r.y + r.height; y += bandRows)
    {
      const int rows = std::min(bandRows, r.y + r.height - y);
      const tableshade::PixelRect band{ r.x, y, r.width, rows };
      windowColor.Read(band, frame.Output(), width);
      readTarget(FlagsTarget, band, GL_RED_INTEGER, 1, frame.Flags());
      if (samples > 0)
      {
        multisampled.Slots().Add(frame, band);
      }
      // The other words are read only between the band's outermost covered columns, which its
      // flags show: the kernel uses no other pixel's.
      const tableshade::PixelRect columns = tableshade::CoveredColumns(frame, band);
      if (readDepth)
      {
        readTarget(DepthWordTarget, columns, GL_RED_INTEGER, 1, frame.Depth());
      }
      readTarget(SurfaceTarget, columns, GL_RGBA_INTEGER, tableshade::FrameBuffer::SurfaceWords,
        frame.Surface());
      this->Gate_.Open(y + rows);
    }
  }
  this->ReadDone = std::chrono::steady_clock::now();
}

} // namespace tableshade::rendering
