// SPDX-License-Identifier: BSD-3-Clause
#include "ShadingKernel.h"

#include "SpanInputs.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>

// Implementation notes.
//
// d = (N.L) / (|N| |L|) times the diffuse color, and the table's s^n times the specular color,
// for every light. Back-facing to a light (N.L <= 0) contributes nothing, specular included.
// Positional lights use VTK's attenuation 1 / (a0 + a1 d + a2 d^2) (non-positive denominators
// switch the light off, the factor is capped at AttenuationLimit) and its spot cone, whose
// falloff coneDot^e is a table look-up too. A zero-length or non-finite normal shades as
// ambient only. Pixels no surface covers keep the output's value or take a background word
// (SetBackground), and their linear colors are 0; surfaces drawn without lighting keep their
// ambient color. Prepare() resolves the lights' table rows, which may build one when a new
// exponent appears; the shading calls only read the kernel. The vectorised body is
// ShadeSpan-inl.h.

namespace tableshade
{
namespace
{
bool IsFinite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// v / |v|, or zero when v has no usable direction.
glm::vec3 NormalizedOrZero(const glm::vec3& v)
{
  const float lengthSquared = glm::dot(v, v);
  if (!(lengthSquared > 0.0f) || !std::isfinite(lengthSquared))
  {
    return glm::vec3(0.0f);
  }
  return v / std::sqrt(lengthSquared);
}

void Copy(const glm::vec3& from, float to[3])
{
  to[0] = from.x;
  to[1] = from.y;
  to[2] = from.z;
}

} // namespace

namespace detail
{
struct ShadeTask
{
  const ShadingKernel* kernel;
  FrameBuffer* frame;
  SpanShader shader;
  PixelRect rect;
  LinearImage* linear;
  RowGate* gate;
  ShadingKernel::RecordPlacement placement;
  std::atomic<std::size_t> covered;
  std::atomic<std::size_t> lit;

  static void Run(void* context, int index)
  {
    auto* t = static_cast<ShadeTask*>(context);
    PixelRect band = t->rect;
    band.y += index * ShadingKernel::RowsPerTask;
    band.height = std::min(ShadingKernel::RowsPerTask, t->rect.y + t->rect.height - band.y);
    if (t->gate != nullptr)
    {
      // A row that ends at the frame's right edge ends in a whole vector that reads on into the
      // next row's first pixels (its extra lanes are dropped): that row must not be being
      // written either.
      int end = band.y + band.height;
      if (t->rect.x + t->rect.width == t->frame->Width() && end < t->frame->Height())
      {
        ++end;
      }
      t->gate->Wait(end);
    }
    const ShadedPixels counts =
      t->kernel->ShadeRectPlaced(*t->frame, band, t->shader, t->linear, t->placement);
    t->covered += counts.covered;
    t->lit += counts.lit;
  }
};
} // namespace detail

namespace
{
using detail::ShadeTask;

// The lead of ShadeWhile, after which no task may wait any longer.
struct GateLead
{
  TaskFunction lead;
  void* context;
  RowGate* gate;

  static void Run(void* context, int) noexcept
  {
    auto* l = static_cast<GateLead*>(context);
    l->lead(l->context, 0);
    l->gate->OpenAll();
  }
};

// A local viewer looks from the view-space origin. When every pixel's ray passes through it (the
// projection's centre, P^-1 (0, 0, 1, 0), is the origin: any frustum, symmetric or not), any
// point of the ray gives the direction to the viewer and the depth is not needed. Sheared
// projections move the centre off the eye (VTK's stereo shear, ViewShear, a camera's
// UserTransform), and each surface's own point is needed.
bool EyeIsProjectionCentre(const glm::mat4& inverseProjection)
{
  const glm::vec4 centre = inverseProjection[2];
  const float offset = std::abs(centre.x) + std::abs(centre.y) + std::abs(centre.z);
  return offset <= 1.0e-6f * std::abs(centre.w);
}
} // namespace

ShadingKernel::ShadingKernel() = default;
ShadingKernel::~ShadingKernel() = default;
ShadingKernel::ShadingKernel(const ShadingKernel& other) = default;
ShadingKernel& ShadingKernel::operator=(const ShadingKernel& other) = default;
ShadingKernel::ShadingKernel(ShadingKernel&& other) noexcept = default;
ShadingKernel& ShadingKernel::operator=(ShadingKernel&& other) noexcept = default;

std::size_t ShadingKernel::ActiveLightCount() const
{
  return this->Lights_.size();
}

void ShadingKernel::Prepare(FrameBuffer& frame, const Light* lights, std::size_t lightCount,
  const ShadingSettings& settings, const ViewProjection& view)
{
  this->Settings_ = settings;
  this->Lights_.clear();
  bool positionalLights = false;
  this->PerPixelViewer_ = settings.localViewer;
  // The viewer looks down -z from infinity: a directional light's H is its own, not the pixel's.
  const bool halfwayPerLight = !this->PerPixelViewer_ && settings.model == SpecularModel::Halfway;
  SpecularTable& table = frame.Table();
  for (std::size_t i = 0; i < lightCount; ++i)
  {
    const Light& light = lights[i];
    detail::PreparedLight prepared{};
    const glm::vec3 color = UsableColor(light);
    if (color == glm::vec3(0.0f))
    {
      continue;
    }
    Copy(color, prepared.color);
    prepared.positional = light.positional;
    if (light.positional)
    {
      if (!IsFinite(light.position) || !IsFinite(light.attenuation))
      {
        continue;
      }
      Copy(light.position, prepared.position);
      Copy(light.attenuation, prepared.attenuation);
      // VTK's convention: a cone of 90 degrees or more is no spot at all.
      prepared.spot = light.coneAngle < 90.0f;
      if (prepared.spot)
      {
        const glm::vec3 axis = NormalizedOrZero(light.direction);
        if (axis == glm::vec3(0.0f))
        {
          continue;
        }
        Copy(axis, prepared.spotAxis);
        prepared.coneCosine = std::cos(glm::radians(light.coneAngle));
        prepared.spotRow = table.RowFor(light.spotExponent);
      }
      positionalLights = true;
    }
    else
    {
      const glm::vec3 toLight = NormalizedOrZero(light.direction);
      if (toLight == glm::vec3(0.0f))
      {
        continue;
      }
      Copy(toLight, prepared.toLight);
      if (halfwayPerLight)
      {
        Copy(NormalizedOrZero(toLight + glm::vec3(0.0f, 0.0f, 1.0f)), prepared.halfway);
        prepared.fixedHalfway = true;
      }
    }
    this->Lights_.push_back(prepared);
  }
  this->InverseProjection_ = glm::inverse(view.projection);
  this->NeedDepth_ = ReadsDepth(positionalLights, settings, view);
  this->NeedPosition_ = this->NeedDepth_ || this->PerPixelViewer_;
}

bool ShadingKernel::ReadsDepth(
  bool positionalLights, const ShadingSettings& settings, const ViewProjection& view)
{
  return positionalLights ||
    (settings.localViewer && !EyeIsProjectionCentre(glm::inverse(view.projection)));
}

ShadedPixels ShadingKernel::ShadeRect(
  FrameBuffer& frame, const PixelRect& rect, LinearImage* linear) const
{
  return this->ShadeRectPlaced(frame, rect, nullptr, linear, {});
}

ShadedPixels ShadingKernel::ShadeRectPlaced(FrameBuffer& frame, const PixelRect& rect,
  detail::SpanShader shader, LinearImage* linear, const RecordPlacement& placement) const
{
  const PixelRect clipped = rect.ClippedTo(frame.Width(), frame.Height());
  if (clipped.Empty())
  {
    return {};
  }
  const SpecularTable& table = placement.table != nullptr ? *placement.table : frame.Table();
  detail::SpanInputs in{};
  in.surface = frame.Surface();
  in.flags = frame.Flags();
  in.depth = frame.Depth();
  in.out = frame.Output();
  in.frameTag = frame.FrameTag();
  in.fillBackground = this->Background_.has_value();
  in.background = this->Background_.value_or(0u);
  const bool linearFits =
    linear != nullptr && linear->Width() == frame.Width() && linear->Height() == frame.Height();
  for (int c = 0; c < 3; ++c)
  {
    in.linear[c] = linearFits ? linear->Data(c) : nullptr;
  }
  in.width = frame.Width();
  in.height = frame.Height();
  in.pixels = placement.pixels;
  in.viewWidth = placement.pixels != nullptr ? placement.viewWidth : in.width;
  in.viewHeight = placement.pixels != nullptr ? placement.viewHeight : in.height;
  detail::SetTableInputs(table, in);
  in.lights = this->Lights_.data();
  in.lightCount = static_cast<int>(this->Lights_.size());
  in.needPosition = this->NeedPosition_;
  in.needDepth = this->NeedDepth_;
  in.perPixelViewer = this->PerPixelViewer_;
  in.model = this->Settings_.model;
  in.zeroPowerRow = -1;
  in.sprites = frame.Sprites().Any();
  for (int c = 0; c < packing::SpriteClasses; ++c)
  {
    in.spriteRadii[c] = frame.Sprites().radius[c];
  }
  if (this->Settings_.zeroPowerFacingAway)
  {
    // Looked for only where asked: the search runs over the table's rows.
    bool zeroPowerFound = false;
    const SpecularRow zeroPower = table.FindRow(0.0f, zeroPowerFound);
    in.zeroPowerRow = zeroPowerFound ? static_cast<std::int32_t>(zeroPower) : -1;
  }
  for (int column = 0; column < 4; ++column)
  {
    for (int row = 0; row < 4; ++row)
    {
      in.inverseProjection[4 * column + row] = this->InverseProjection_[column][row];
    }
  }
  ShadedPixels counts;
  for (int row = clipped.y; row < clipped.y + clipped.height; ++row)
  {
    counts += shader != nullptr ? shader(in, row, clipped.x, clipped.x + clipped.width)
                                : detail::ShadeSpan(in, row, clipped.x, clipped.x + clipped.width);
  }
  return counts;
}

ShadedPixels ShadingKernel::Shade(
  FrameBuffer& frame, TaskRunner& runner, const PixelRect& rect, LinearImage* linear) const
{
  return this->ShadeWith(frame, runner, rect, nullptr, linear);
}

ShadedPixels ShadingKernel::ShadeWith(FrameBuffer& frame, TaskRunner& runner, const PixelRect& rect,
  detail::SpanShader shader, LinearImage* linear) const
{
  const PixelRect clipped = rect.ClippedTo(frame.Width(), frame.Height());
  if (clipped.Empty())
  {
    return {};
  }
  ShadeTask task{ this, &frame, shader, clipped, linear, nullptr, {}, { 0 }, { 0 } };
  const int taskCount = (clipped.height + RowsPerTask - 1) / RowsPerTask;
  runner.Run(taskCount, &ShadeTask::Run, &task);
  return { task.covered.load(), task.lit.load() };
}

ShadedPixels ShadingKernel::ShadeWhile(FrameBuffer& frame, TaskRunner& runner,
  const PixelRect& rect, RowGate& gate, TaskFunction lead, void* leadContext) const
{
  const PixelRect clipped = rect.ClippedTo(frame.Width(), frame.Height());
  gate.Close();
  GateLead gateLead{ lead, leadContext, &gate };
  ShadeTask task{ this, &frame, nullptr, clipped, nullptr, &gate, {}, { 0 }, { 0 } };
  const int taskCount = clipped.Empty() ? 0 : (clipped.height + RowsPerTask - 1) / RowsPerTask;
  runner.RunWhile(&GateLead::Run, &gateLead, taskCount, &ShadeTask::Run, &task);
  return { task.covered.load(), task.lit.load() };
}

ShadedPixels ShadingKernel::ShadeRecords(FrameBuffer& records, int rows, const SpecularTable& table,
  const std::uint32_t* pixels, int viewWidth, int viewHeight, TaskRunner& runner) const
{
  const PixelRect all =
    PixelRect{ 0, 0, records.Width(), rows }.ClippedTo(records.Width(), records.Height());
  if (all.Empty() || pixels == nullptr || viewWidth <= 0 || viewHeight <= 0)
  {
    return {};
  }
  ShadeTask task{ this, &records, nullptr, all, nullptr, nullptr,
    { &table, pixels, viewWidth, viewHeight }, { 0 }, { 0 } };
  const int taskCount = (all.height + RowsPerTask - 1) / RowsPerTask;
  runner.Run(taskCount, &ShadeTask::Run, &task);
  return { task.covered.load(), task.lit.load() };
}

} // namespace tableshade
