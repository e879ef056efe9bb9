// SPDX-License-Identifier: BSD-3-Clause
// An oracle for the patent's halfway model that shares nothing with the pass: VTK's own mapper
// draws the actor, with its light code replaced by the halfway formula and GLSL's pow.
#ifndef TABLESHADE_TESTS_HALFWAY_ORACLE_H
#define TABLESHADE_TESTS_HALFWAY_ORACLE_H

class vtkActor;

namespace tableshade::test
{

/// Makes `actor`, drawn without a render pass, shade as the patent's model does with VTK's
/// own light uniforms: for each of the renderer's `lightCount` switched-on lights (VTK's order),
/// diffuse max(0, N.L) and specular max(0, N.H)^n with H = normalize(L + V), both times the
/// light's color and, for positional lights, VTK's attenuation and spot cone. V is
/// normalize(-position) with `localViewer`, else the view direction. `positional`: whether the
/// renderer holds a positional light (VTK then declares the positional uniforms).
void UseHalfwayOracle(vtkActor* actor, int lightCount, bool positional, bool localViewer);

} // namespace tableshade::test

#endif
