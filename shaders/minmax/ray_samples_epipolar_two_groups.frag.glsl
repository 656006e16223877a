#version 450
#extension GL_GOOGLE_include_directive : require
// Epipolar sampling: the walk at the samples (ray_samples.glsl).
#define RAY_SAMPLES 1
// Variant: point and spot lights whose tables are two lane groups (gpu_tables.hpp: grey
// sigma_t and T, 5 to 8 terms).
#define TWO_LANE_GROUPS 1
#include "minmax/scatter.glsl"
