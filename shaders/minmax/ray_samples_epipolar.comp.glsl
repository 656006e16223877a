#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of ray_samples_epipolar.frag.
#define COMPUTE_FORM 1
// Epipolar sampling: the walk at the samples (ray_samples.glsl).
#define RAY_SAMPLES 1
// Variant: point and spot lights (plain or per-row prefix sums, by mm.textured).
#include "minmax/scatter.glsl"
