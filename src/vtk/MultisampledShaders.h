// SPDX-License-Identifier: BSD-3-Clause
// Internal to TableShade::Rendering: the GLSL of the multisampled G-buffer's stages
// (MultisampledGBuffer.h), each completed with its SAMPLES constant where it is built.
#ifndef TABLESHADE_MULTISAMPLED_SHADERS_H
#define TABLESHADE_MULTISAMPLED_SHADERS_H

namespace tableshade::rendering
{

/// Classify(): each pixel's first sample into the single-sampled targets, and its sample map.
extern const char* const SampleClassifyShader;
/// ShadeExtraRecords(): the surface of each slot of the compact list, gathered from its pixel.
extern const char* const SampleGatherShader;
/// Composite(): every sample its own surface's color (MASKED and SLOTS pick the way).
extern const char* const SampleCompositeShader;
/// Composite() with sample masks: the vertex stage of a point at each slot's pixel.
extern const char* const SlotPointShader;

} // namespace tableshade::rendering

#endif
