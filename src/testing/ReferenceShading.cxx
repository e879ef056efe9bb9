// SPDX-License-Identifier: BSD-3-Clause
#include "ReferenceShading.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace tableshade::test
{
namespace
{
constexpr double DiscontinuityMargin = 1.0e-5;

double Clamp01(double x)
{
  return std::isnan(x) ? 0.0 : std::clamp(x, 0.0, 1.0);
}

bool Usable(const glm::dvec3& v)
{
  const double length = glm::length(v);
  return std::isfinite(length) && length > 0.0;
}

// max(0, s)^n, as VTK's shaders take it (0^0 = 1); NaN s gives 0.
double PowerOf(double s, double n)
{
  n = std::isnan(n) ? 0.0 : std::clamp(n, 0.0, 128.0);
  if (std::isnan(s))
  {
    return 0.0;
  }
  return std::pow(std::clamp(s, 0.0, 1.0), n);
}

// The pixel's view-space point: on its ray, at the surface's view-space z. A point sprite's
// pixels are lit at its centre, `shift` pixels away.
glm::dvec3 ViewPoint(const FrameBuffer& frame, const ViewProjection& view, int x, int y,
  double viewZ, const glm::dvec2& shift)
{
  const glm::dmat4 inverse = glm::inverse(glm::dmat4(view.projection));
  const auto unprojected = [&](double ndcZ)
  {
    const glm::dvec4 homogeneous = inverse *
      glm::dvec4(2.0 * (x + 0.5 + shift.x) / frame.Width() - 1.0,
        2.0 * (y + 0.5 + shift.y) / frame.Height() - 1.0, ndcZ, 1.0);
    return glm::dvec3(homogeneous) / homogeneous.w;
  };
  const glm::dvec3 onRay = unprojected(0.0);
  const glm::dvec3 along = unprojected(1.0) - onRay;
  const double t = (viewZ - onRay.z) / along.z;
  return std::isfinite(t) ? onRay + t * along : onRay;
}

// How one light reaches a point: the unit direction to it, and the attenuation and spot factor
// (both 1 for a directional light). `reaches` is false where the light adds nothing.
struct Illumination
{
  bool reaches = false;
  glm::dvec3 toLight{ 0.0 };
  double attenuation = 1.0;
  double spotFactor = 1.0;
};

Illumination PositionalIllumination(
  const Light& light, const glm::dvec3& position, bool& nearDiscontinuity)
{
  Illumination result;
  const glm::dvec3 offset = glm::dvec3(light.position) - position;
  const double distance = glm::length(offset);
  if (!(distance > 0.0))
  {
    return result;
  }
  result.toLight = offset / distance;
  const glm::dvec3 a(light.attenuation);
  const double denominator = a.x + a.y * distance + a.z * distance * distance;
  if (!(denominator > 0.0))
  {
    return result;
  }
  result.attenuation = std::min(1.0 / denominator, 1.0e6);
  if (light.coneAngle < 90.0f)
  {
    const glm::dvec3 axis(light.direction);
    if (!Usable(axis))
    {
      return result;
    }
    const double coneDot = -glm::dot(result.toLight, axis / glm::length(axis));
    const double coneCosine = std::cos(double(light.coneAngle) * M_PI / 180.0);
    nearDiscontinuity = nearDiscontinuity || std::abs(coneDot - coneCosine) < DiscontinuityMargin;
    if (coneDot < coneCosine)
    {
      return result;
    }
    result.spotFactor = PowerOf(coneDot, light.spotExponent);
  }
  result.reaches = true;
  return result;
}

Illumination IlluminationOf(const Light& light, const glm::dvec3& position, bool& nearDiscontinuity)
{
  if (light.positional)
  {
    return PositionalIllumination(light, position, nearDiscontinuity);
  }
  Illumination result;
  if (Usable(glm::dvec3(light.direction)))
  {
    result.toLight = glm::normalize(glm::dvec3(light.direction));
    result.reaches = true;
  }
  return result;
}

// The base of the specular power: element 5, s = (N.H) / (|N| |H|), or VTK's s = R.V.
double SpecularBaseOf(SpecularModel model, const glm::dvec3& normal, const glm::dvec3& toLight,
  const glm::dvec3& toViewer)
{
  if (model == SpecularModel::Halfway)
  {
    const glm::dvec3 halfway = toLight + toViewer;
    const double length = glm::length(halfway);
    return length > 0.0 ? glm::dot(normal, halfway) / (glm::length(normal) * length) : 0.0;
  }
  const glm::dvec3 unitNormal = glm::normalize(normal);
  const glm::dvec3 reflected = 2.0 * glm::dot(unitNormal, toLight) * unitNormal - toLight;
  return glm::dot(reflected, toViewer);
}
} // namespace

ReferencePixel ReferenceShade(const FrameBuffer& frame, const std::vector<Light>& lights,
  const ShadingSettings& settings, const ViewProjection& view, int x, int y)
{
  const GBufferPixel pixel = frame.Pixel(x, y);
  const glm::dvec3 ambient(pixel.ambient);
  const glm::dvec3 normal(pixel.normal);
  const glm::dvec3 diffuseColor(pixel.diffuse);
  const glm::dvec3 specularColor(pixel.specular);

  ReferencePixel result;
  if (!pixel.covered)
  {
    return result; // no surface: 0
  }
  result.color = glm::dvec3(Clamp01(ambient.x), Clamp01(ambient.y), Clamp01(ambient.z));
  if (!pixel.lit || !Usable(normal))
  {
    return result;
  }
  const bool hasSpecular =
    pixel.row >= 0 && static_cast<std::size_t>(pixel.row) < frame.Table().RowCount();
  const double exponent =
    hasSpecular ? frame.Table().RowExponent(static_cast<SpecularRow>(pixel.row)) : 0.0;
  const double radius = pixel.spriteClass > 0 ? frame.Sprites().radius[pixel.spriteClass] : 0.0;
  const glm::dvec3 unit = normal / glm::length(normal);
  const glm::dvec3 position =
    ViewPoint(frame, view, x, y, pixel.viewZ, -radius * glm::dvec2(unit.x, unit.y));
  glm::dvec3 toViewer(0.0, 0.0, 1.0);
  if (settings.localViewer && Usable(position))
  {
    toViewer = -position / glm::length(position);
  }

  glm::dvec3 sum = ambient;
  for (const Light& light : lights)
  {
    const Illumination lit = IlluminationOf(light, position, result.nearDiscontinuity);
    if (!lit.reaches)
    {
      continue;
    }
    // Element 6: d = (N.L) / (|N| |L|).
    const double d =
      glm::dot(normal, lit.toLight) / (glm::length(normal) * glm::length(lit.toLight));
    result.nearDiscontinuity = result.nearDiscontinuity || std::abs(d) < DiscontinuityMargin;
    if (!(d > 0.0) || !(lit.attenuation * lit.spotFactor > 0.0))
    {
      continue;
    }
    const double s = SpecularBaseOf(settings.model, normal, lit.toLight, toViewer);
    const double power = hasSpecular ? PowerOf(s, exponent) : 0.0;
    const glm::dvec3 color(UsableColor(light));
    const glm::dvec3 unspotted =
      lit.attenuation * color * (d * diffuseColor + power * specularColor);
    sum += lit.spotFactor * unspotted;
    if (hasSpecular)
    {
      result.specularWeight += lit.spotFactor * lit.attenuation * color * specularColor;
    }
    if (light.positional && light.coneAngle < 90.0f)
    {
      result.spotWeight += unspotted;
    }
  }
  result.color = glm::dvec3(Clamp01(sum.x), Clamp01(sum.y), Clamp01(sum.z));
  return result;
}

} // namespace tableshade::test
