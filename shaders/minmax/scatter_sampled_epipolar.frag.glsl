#version 450
#extension GL_GOOGLE_include_directive : require
// Epipolar sampling: the pixels, from the samples or their own walk (ray_samples.glsl).
#define SAMPLED_SCATTER 1
// Variant: point and spot lights (plain or per-row prefix sums, by mm.textured).
#include "minmax/scatter.glsl"
