#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of ray_samples_epipolar_one_group.frag.
#define COMPUTE_FORM 1
// Epipolar sampling: the walk at the samples (ray_samples.glsl).
#define RAY_SAMPLES 1
// Variant: point and spot lights whose tables are one lane group (gpu_tables.hpp: grey
// sigma_t and T, at most 4 terms).
#define ONE_LANE_GROUP 1
#include "minmax/scatter.glsl"
