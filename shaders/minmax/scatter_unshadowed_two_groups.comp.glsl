#version 450
#extension GL_GOOGLE_include_directive : require
// Compute form of scatter_unshadowed_two_groups.frag.
#define COMPUTE_FORM 1
// Variant: point and spot lights whose tables are two lane groups (gpu_tables.hpp), nothing
// casting a shadow into the visible volume.
#define TWO_LANE_GROUPS 1
#include "minmax/scatter_unshadowed.glsl"
