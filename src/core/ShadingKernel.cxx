// SPDX-License-Identifier: BSD-3-Clause
#include "ShadingKernel.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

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

struct ShadeTask
{
  const ShadingKernel* kernel;
  FrameBuffer* frame;
  ShadingKernel::PowerSource power;
  int rowBegin;
  int rowEnd;
};

detail::PowerSource ToDetail(ShadingKernel::PowerSource power)
{
  switch (power)
  {
    case ShadingKernel::PowerSource::StdPow:
      return detail::PowerSource::StdPow;
    case ShadingKernel::PowerSource::VectorExpLog:
      return detail::PowerSource::VectorExpLog;
    case ShadingKernel::PowerSource::Table:
      break;
  }
  return detail::PowerSource::Table;
}
} // namespace

void ShadingKernel::Prepare(FrameBuffer& frame,
  const Light* lights,
  std::size_t lightCount,
  const ShadingSettings& settings,
  const ViewProjection& view)
{
  this->Settings_ = settings;
  this->Lights_.clear();
  this->NeedPosition_ = false;
  SpecularTable& table = frame.Table();
  for (std::size_t i = 0; i < lightCount; ++i)
  {
    const Light& light = lights[i];
    detail::PreparedLight prepared{};
    const glm::vec3 color =
      IsFinite(light.color) ? glm::max(light.color, glm::vec3(0.0f)) : glm::vec3(0.0f);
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
        prepared.coneCosine = std::cos(glm::radians(std::max(light.coneAngle, 0.0f)));
        prepared.spotRow = table.RowFor(light.spotExponent);
      }
      this->NeedPosition_ = true;
    }
    else
    {
      const glm::vec3 toLight = NormalizedOrZero(light.direction);
      if (toLight == glm::vec3(0.0f))
      {
        continue;
      }
      Copy(toLight, prepared.toLight);
    }
    this->Lights_.push_back(prepared);
  }
  this->PerPixelViewer_ = settings.localViewer && !view.parallel;
  this->NeedPosition_ = this->NeedPosition_ || this->PerPixelViewer_;
  this->InverseProjection_ = glm::inverse(view.projection);
}

void ShadingKernel::ShadeRows(FrameBuffer& frame, int rowBegin, int rowEnd, PowerSource power) const
{
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, frame.Height());
  if (rowBegin >= rowEnd || frame.Width() == 0)
  {
    return;
  }
  const SpecularTable& table = frame.Table();
  detail::SpanInputs in{};
  for (int c = 0; c < 3; ++c)
  {
    in.ambient[c] = frame.Data(static_cast<Plane>(static_cast<int>(Plane::AmbientR) + c));
    in.normal[c] = frame.Data(static_cast<Plane>(static_cast<int>(Plane::NormalX) + c));
    in.diffuse[c] = frame.Data(static_cast<Plane>(static_cast<int>(Plane::DiffuseR) + c));
    in.specular[c] = frame.Data(static_cast<Plane>(static_cast<int>(Plane::SpecularR) + c));
    in.out[c] = frame.Data(static_cast<Plane>(static_cast<int>(Plane::OutputR) + c));
  }
  in.depth = frame.Data(Plane::Depth);
  in.rows = frame.SpecularRows();
  in.width = frame.Width();
  in.height = frame.Height();
  in.rowCount = static_cast<std::uint32_t>(table.RowCount());
  if (in.rowCount > 0)
  {
    in.mantissaPairs = table.MantissaPairs(0);
    in.octave = table.Octave(0);
    in.exponents = table.Exponents();
  }
  in.intervals = static_cast<std::uint32_t>(table.Resolution());
  in.mantissaShift = table.MantissaShift();
  in.lights = this->Lights_.data();
  in.lightCount = static_cast<int>(this->Lights_.size());
  in.needPosition = this->NeedPosition_;
  in.perPixelViewer = this->PerPixelViewer_;
  in.model = this->Settings_.model;
  for (int column = 0; column < 4; ++column)
  {
    for (int row = 0; row < 4; ++row)
    {
      in.inverseProjection[4 * column + row] = this->InverseProjection_[column][row];
    }
  }
  const std::size_t width = static_cast<std::size_t>(frame.Width());
  detail::ShadeSpan(in,
    static_cast<std::size_t>(rowBegin) * width,
    static_cast<std::size_t>(rowEnd) * width,
    ToDetail(power));
}

void ShadingKernel::Shade(FrameBuffer& frame, TaskRunner& runner, PowerSource power) const
{
  this->Shade(frame, runner, 0, frame.Height(), power);
}

void ShadingKernel::Shade(FrameBuffer& frame,
  TaskRunner& runner,
  int rowBegin,
  int rowEnd,
  PowerSource power) const
{
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, frame.Height());
  if (rowBegin >= rowEnd)
  {
    return;
  }
  ShadeTask task{ this, &frame, power, rowBegin, rowEnd };
  const int taskCount = (rowEnd - rowBegin + RowsPerTask - 1) / RowsPerTask;
  runner.Run(
    taskCount,
    [](void* context, int index)
    {
      const auto* t = static_cast<const ShadeTask*>(context);
      const int first = t->rowBegin + index * RowsPerTask;
      t->kernel->ShadeRows(*t->frame, first, std::min(first + RowsPerTask, t->rowEnd), t->power);
    },
    &task);
}

} // namespace tableshade
