#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of scatter_sampled_directional.frag.
#define COMPUTE_FORM 1
// Epipolar sampling: the pixels, from the samples or their own walk (ray_samples.glsl).
#define SAMPLED_SCATTER 1
// Variant: directional light (closed-form lit runs).
#define SCATTER_DIRECTIONAL 1
#include "minmax/scatter.glsl"
