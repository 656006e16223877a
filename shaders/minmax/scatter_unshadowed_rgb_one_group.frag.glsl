#version 450
#extension GL_GOOGLE_include_directive : require
// Variant: point and spot lights whose tables are one lane group in each of three channels
// (gpu_tables.hpp), nothing casting a shadow into the visible volume.
#define THREE_CHANNELS_ONE_GROUP 1
#include "minmax/scatter_unshadowed.glsl"
