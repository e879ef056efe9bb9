// SPDX-License-Identifier: BSD-3-Clause
#include "ShadingKernel.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace tableshade
{
namespace
{
// x if it is positive, else 0; NaN gives 0.
inline float Positive(float x)
{
  return x > 0.0f ? x : 0.0f;
}

// x clamped to [0, 1]; NaN gives 0.
inline float Saturate(float x)
{
  return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;
}

inline bool IsFinite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// v / |v|, or `fallback` when v has no usable direction.
inline glm::vec3 NormalizedOr(const glm::vec3& v, const glm::vec3& fallback)
{
  const float lengthSquared = glm::dot(v, v);
  if (!(lengthSquared > 0.0f) || !std::isfinite(lengthSquared))
  {
    return fallback;
  }
  return v / std::sqrt(lengthSquared);
}

struct ShadeTask
{
  const ShadingKernel* kernel;
  FrameBuffer* frame;
  int height;
};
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
    PreparedLight prepared{};
    prepared.color =
      IsFinite(light.color) ? glm::max(light.color, glm::vec3(0.0f)) : glm::vec3(0.0f);
    prepared.positional = light.positional;
    if (prepared.color == glm::vec3(0.0f))
    {
      continue;
    }
    if (light.positional)
    {
      if (!IsFinite(light.position) || !IsFinite(light.attenuation))
      {
        continue;
      }
      prepared.position = light.position;
      prepared.attenuation = light.attenuation;
      // VTK's convention: a cone of 90 degrees or more is no spot at all.
      prepared.spot = light.coneAngle < 90.0f;
      if (prepared.spot)
      {
        prepared.spotAxis = NormalizedOr(light.direction, glm::vec3(0.0f));
        prepared.coneCosine = std::cos(glm::radians(std::max(light.coneAngle, 0.0f)));
        prepared.spotRow = table.RowFor(light.spotExponent);
        if (prepared.spotAxis == glm::vec3(0.0f))
        {
          continue;
        }
      }
      this->NeedPosition_ = true;
    }
    else
    {
      prepared.toLight = NormalizedOr(light.direction, glm::vec3(0.0f));
      if (prepared.toLight == glm::vec3(0.0f))
      {
        continue;
      }
    }
    this->Lights_.push_back(prepared);
  }
  this->PerPixelViewer_ = settings.localViewer && !view.parallel;
  this->NeedPosition_ = this->NeedPosition_ || this->PerPixelViewer_;
  this->InverseProjection_ = glm::inverse(view.projection);
}

void ShadingKernel::ShadeRows(FrameBuffer& frame, int rowBegin, int rowEnd) const
{
  rowBegin = std::max(rowBegin, 0);
  rowEnd = std::min(rowEnd, frame.Height());
  for (int row = rowBegin; row < rowEnd; ++row)
  {
    this->ShadeRow(frame, row);
  }
}

void ShadingKernel::Shade(FrameBuffer& frame, TaskRunner& runner) const
{
  ShadeTask task{ this, &frame, frame.Height() };
  const int taskCount = (frame.Height() + RowsPerTask - 1) / RowsPerTask;
  runner.Run(
    taskCount,
    [](void* context, int index)
    {
      const auto* t = static_cast<const ShadeTask*>(context);
      t->kernel->ShadeRows(*t->frame, index * RowsPerTask, (index + 1) * RowsPerTask);
    },
    &task);
}

void ShadingKernel::ShadeRow(FrameBuffer& frame, int row) const
{
  const int width = frame.Width();
  const int height = frame.Height();
  const std::size_t first = static_cast<std::size_t>(row) * static_cast<std::size_t>(width);
  const float* ambient[3] = { frame.Data(Plane::AmbientR) + first,
    frame.Data(Plane::AmbientG) + first,
    frame.Data(Plane::AmbientB) + first };
  const float* depth = frame.Data(Plane::Depth) + first;
  const float* normal[3] = { frame.Data(Plane::NormalX) + first,
    frame.Data(Plane::NormalY) + first,
    frame.Data(Plane::NormalZ) + first };
  const float* diffuse[3] = { frame.Data(Plane::DiffuseR) + first,
    frame.Data(Plane::DiffuseG) + first,
    frame.Data(Plane::DiffuseB) + first };
  const float* specular[3] = { frame.Data(Plane::SpecularR) + first,
    frame.Data(Plane::SpecularG) + first,
    frame.Data(Plane::SpecularB) + first };
  const SpecularRow* rows = frame.SpecularRows() + first;
  float* out[3] = { frame.Data(Plane::OutputR) + first,
    frame.Data(Plane::OutputG) + first,
    frame.Data(Plane::OutputB) + first };
  const SpecularTable& table = frame.Table();
  const std::size_t rowCount = table.RowCount();
  const glm::vec3 viewDirection(0.0f, 0.0f, 1.0f);
  const float ndcY = 2.0f * (static_cast<float>(row) + 0.5f) / static_cast<float>(height) - 1.0f;

  for (int x = 0; x < width; ++x)
  {
    const glm::vec3 base(ambient[0][x], ambient[1][x], ambient[2][x]);
    const float z = depth[x];
    const glm::vec3 n(normal[0][x], normal[1][x], normal[2][x]);
    const float normalLengthSquared = glm::dot(n, n);
    const bool covered = z < 1.0f && z >= 0.0f;
    if (!covered || !(normalLengthSquared > 0.0f) || !std::isfinite(normalLengthSquared))
    {
      out[0][x] = Saturate(base.x);
      out[1][x] = Saturate(base.y);
      out[2][x] = Saturate(base.z);
      continue;
    }
    const glm::vec3 unitNormal = n / std::sqrt(normalLengthSquared);

    glm::vec3 position(0.0f);
    if (this->NeedPosition_)
    {
      const float ndcX = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(width) - 1.0f;
      const glm::vec4 clip =
        this->InverseProjection_ * glm::vec4(ndcX, ndcY, 2.0f * z - 1.0f, 1.0f);
      position = clip.w != 0.0f ? glm::vec3(clip) / clip.w : glm::vec3(0.0f);
    }
    const glm::vec3 toViewer =
      this->PerPixelViewer_ ? NormalizedOr(-position, viewDirection) : viewDirection;
    const SpecularRow specularRow = rows[x];
    const bool hasSpecular = specularRow < rowCount;

    glm::vec3 diffuseSum(0.0f);
    glm::vec3 specularSum(0.0f);
    for (const PreparedLight& light : this->Lights_)
    {
      glm::vec3 toLight = light.toLight;
      float attenuation = 1.0f;
      if (light.positional)
      {
        const glm::vec3 offset = light.position - position;
        const float distance = glm::length(offset);
        toLight = NormalizedOr(offset, glm::vec3(0.0f));
        const float denominator = light.attenuation.x + distance * light.attenuation.y +
                                  distance * distance * light.attenuation.z;
        attenuation = denominator > 0.0f ? std::min(1.0f / denominator, AttenuationLimit) : 0.0f;
        if (light.spot)
        {
          const float coneDot = -glm::dot(toLight, light.spotAxis);
          attenuation =
            coneDot >= light.coneCosine ? attenuation * table.Lookup(coneDot, light.spotRow) : 0.0f;
        }
      }
      const float cosine = glm::dot(unitNormal, toLight);
      if (!(cosine > 0.0f) || !(attenuation > 0.0f))
      {
        continue;
      }
      diffuseSum += (attenuation * cosine) * light.color;
      if (!hasSpecular)
      {
        continue;
      }
      float s = 0.0f;
      if (this->Settings_.model == SpecularModel::Halfway)
      {
        const glm::vec3 halfway = toLight + toViewer;
        const float halfwayLengthSquared = glm::dot(halfway, halfway);
        s = halfwayLengthSquared > 0.0f
              ? glm::dot(unitNormal, halfway) / std::sqrt(halfwayLengthSquared)
              : 0.0f;
      }
      else
      {
        const glm::vec3 reflected = 2.0f * cosine * unitNormal - toLight;
        s = glm::dot(reflected, toViewer);
      }
      specularSum += (attenuation * table.Lookup(s, specularRow)) * light.color;
    }
    for (int c = 0; c < 3; ++c)
    {
      out[c][x] =
        Saturate(base[c] + diffuse[c][x] * diffuseSum[c] + specular[c][x] * specularSum[c]);
    }
  }
}

} // namespace tableshade
