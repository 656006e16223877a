#version 450
#extension GL_GOOGLE_include_directive : require
// Epipolar sampling: the pixels, from the samples or their own walk (ray_samples.glsl).
#define SAMPLED_SCATTER 1
// Variant: point and spot lights whose tables are one lane group (gpu_tables.hpp: grey
// sigma_t and T, at most 4 terms).
#define ONE_LANE_GROUP 1
#include "minmax/scatter.glsl"
