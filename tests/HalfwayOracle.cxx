// SPDX-License-Identifier: BSD-3-Clause
#include "HalfwayOracle.h"

#include <vtkActor.h>
#include <vtkShaderProperty.h>

#include <string>

namespace tableshade::test
{
namespace
{
// One light's terms, added to oracleDiffuse and oracleSpecular; `@` stands for its index.
const char* const DirectionalTerm = R"(
  {
    vec3 L = -lightDirectionVC@;
    float attenuation = 1.0;
)";

const char* const PositionalTerm = R"(
  {
    vec3 L = -lightDirectionVC@;
    float attenuation = 1.0;
    if (lightPositional@ == 1)
    {
      vec3 toLight = lightPositionVC@ - vertexVC.xyz;
      float distance = length(toLight);
      L = normalize(toLight);
      attenuation = 1.0 / (lightAttenuation@.x + lightAttenuation@.y * distance +
        lightAttenuation@.z * distance * distance);
      if (lightConeAngle@ < 90.0)
      {
        float coneDot = dot(-L, normalize(lightDirectionVC@));
        attenuation = coneDot >= cos(radians(lightConeAngle@))
          ? attenuation * pow(coneDot, lightExponent@) : 0.0;
      }
    }
)";

const char* const TermEnd = R"(
    float d = dot(normalVCVSOutput, L);
    if (d > 0.0 && attenuation > 0.0)
    {
      vec3 H = normalize(L + oracleV);
      float s = max(dot(normalVCVSOutput, H), 0.0);
      oracleDiffuse += attenuation * d * lightColor@;
      oracleSpecular += attenuation * pow(s, specularPower) * lightColor@;
    }
  }
)";

std::string WithIndex(std::string code, int index)
{
  for (std::size_t at = code.find('@'); at != std::string::npos; at = code.find('@', at))
  {
    code.replace(at, 1, std::to_string(index));
  }
  return code;
}
} // namespace

void UseHalfwayOracle(vtkActor* actor, int lightCount, bool positional, bool localViewer)
{
  std::string code = localViewer ? "  vec3 oracleV = normalize(-vertexVC.xyz);\n"
                                 : "  vec3 oracleV = vec3(0.0, 0.0, 1.0);\n";
  code += "  vec3 oracleDiffuse = vec3(0.0);\n  vec3 oracleSpecular = vec3(0.0);\n";
  for (int i = 0; i < lightCount; ++i)
  {
    code += WithIndex(std::string(positional ? PositionalTerm : DirectionalTerm) + TermEnd, i);
  }
  code += "  gl_FragData[0] = vec4(ambientColor + oracleDiffuse * diffuseColor +\n"
          "    oracleSpecular * specularColor, opacity);\n";
  // Before VTK's own replacements: its light code then finds no tag to fill, and declares the
  // uniforms the code above reads.
  actor->GetShaderProperty()->AddFragmentShaderReplacement("//VTK::Light::Impl", true, code, false);
}

} // namespace tableshade::test
