#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of ray_samples_directional.frag.
#define COMPUTE_FORM 1
// Epipolar sampling: the walk at the samples (ray_samples.glsl).
#define RAY_SAMPLES 1
// Variant: directional light (closed-form lit runs).
#define SCATTER_DIRECTIONAL 1
#include "minmax/scatter.glsl"
