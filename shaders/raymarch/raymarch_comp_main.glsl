#include "raymarch/raymarch.glsl"

vec4 rayMarchPixel(vec2 pixel) { return vec4(marchRay(pixel), 1.0); }

#define COMPUTE_FORM 1
#define PIXEL_VALUE rayMarchPixel
#include "common/pixel_main.glsl"
