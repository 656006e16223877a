#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of scatter_sampled_epipolar_two_groups.frag.
#define COMPUTE_FORM 1
// Epipolar sampling: the pixels, from the samples or their own walk (ray_samples.glsl).
#define SAMPLED_SCATTER 1
// Variant: point and spot lights whose tables are two lane groups (gpu_tables.hpp: grey
// sigma_t and T, 5 to 8 terms).
#define TWO_LANE_GROUPS 1
#include "minmax/scatter.glsl"
