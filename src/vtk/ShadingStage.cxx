// SPDX-License-Identifier: BSD-3-Clause
#include "ShadingStage.h"

#include "GlmConversions.h"
#include "MultisampledGBuffer.h"
#include "ReadBackStage.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkRenderer.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <new>

namespace tableshade::rendering
{
namespace
{
// Whether the renderer holds a positional light, switched on or not: code run during the draw
// (an observer, a delegate's lights pass) may switch a light on, and CollectLights then takes it.
bool AnyPositionalLight(vtkRenderer* renderer)
{
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetPositional())
    {
      return true;
    }
  }
  return false;
}
} // namespace

std::string ShadingStage::Resize(int width, int height)
{
  try
  {
    this->Frame_.Resize(width, height);
  }
  catch (const std::bad_alloc&)
  {
    return "the CPU frame buffer: out of memory";
  }
  return "";
}

bool ShadingStage::ReadsDepth(vtkRenderer* renderer, const tableshade::ShadingSettings& settings,
  const tableshade::ViewProjection& view)
{
  return tableshade::ShadingKernel::ReadsDepth(AnyPositionalLight(renderer), settings, view);
}

ShadedFrame ShadingStage::ShadeWhileReading(vtkRenderer* renderer, vtkCamera* camera,
  const tableshade::ShadingSettings& settings, const tableshade::ViewProjection& view,
  const tableshade::PixelRect& covered, ReadBackStage& readBack)
{
  this->CollectLights(renderer, camera);
  this->Kernel_.Prepare(this->Frame_, this->Lights, settings, view);
  ShadedFrame result;
  result.prepared = std::chrono::steady_clock::now();
  result.pixels = this->Kernel_.ShadeWhile(
    this->Frame_, this->Runner, covered, readBack.Gate(), &ReadBackStage::ReadBands, &readBack);
  result.read = readBack.Done();
  result.shaded = std::chrono::steady_clock::now();
  return result;
}

tableshade::ShadedPixels ShadingStage::ShadeEdgeSurfaces(
  vtkOpenGLRenderWindow* window, MultisampledGBuffer& multisampled)
{
  return multisampled.ShadeExtraRecords(window, this->Kernel_, this->Frame_.Table(),
    this->Frame_.Sprites(), this->Runner, this->Kernel_.ReadsDepth());
}

void ShadingStage::CollectLights(vtkRenderer* renderer, vtkCamera* camera)
{
  this->Lights.clear();
  const glm::mat4 worldToView = ToGlm(camera->GetModelViewTransformMatrix());
  const glm::mat3 rotation(worldToView);
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || !(light->GetIntensity() > 0.0))
    {
      continue;
    }
    tableshade::Light shading;
    shading.color = ToVec3(light->GetDiffuseColor()) * static_cast<float>(light->GetIntensity());
    double position[3];
    double focalPoint[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focalPoint);
    // VTK's light direction runs from the light to its focal point.
    const glm::vec3 travel = rotation * (ToVec3(focalPoint) - ToVec3(position));
    shading.positional = light->GetPositional() != 0;
    if (shading.positional)
    {
      shading.position = glm::vec3(worldToView * glm::vec4(ToVec3(position), 1.0f));
      shading.direction = travel;
      shading.attenuation = ToVec3(light->GetAttenuationValues());
      shading.coneAngle = static_cast<float>(light->GetConeAngle());
      shading.spotExponent = static_cast<float>(light->GetExponent());
    }
    else
    {
      shading.direction = -travel;
    }
    this->Lights.push_back(shading);
  }
}

bool VtkShadesWithTheHeadlightAlone(vtkRenderer* renderer)
{
  int complexity = 0;
  int count = 0;
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch())
    {
      ++count;
      complexity = std::max(complexity, 1);
    }
    if (complexity == 1 && (count > 1 || !light->LightTypeIsHeadlight()))
    {
      complexity = 2;
    }
    if (light->GetPositional())
    {
      return false;
    }
  }
  return complexity == 1;
}

} // namespace tableshade::rendering
