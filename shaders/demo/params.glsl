layout(push_constant) uniform DemoParams {
    vec2 size;       // target size in texels
    vec2 axis;       // blur: (1,0) or (0,1)
    float frequency; // pattern
    float sigma;     // blur
} params;
