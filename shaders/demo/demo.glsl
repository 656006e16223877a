// Math shared by the fragment and compute forms of the demo passes, so both forms compute
// the same value for the same texel.

// A smooth pattern with detail at several scales, so a blur visibly changes it.
vec4 demoPattern(vec2 pixelCentre, vec2 size, float frequency) {
    vec2 uv = pixelCentre / size;
    float rings = 0.5 + 0.5 * cos(frequency * length(uv - 0.5));
    float stripes = step(0.5, fract(uv.x * frequency * 0.25));
    return vec4(rings, stripes, uv.y, 1.0);
}

const int kBlurRadius = 4;

// Gaussian weight of tap `offset`; the taps of one blur sum to one.
float blurWeight(int offset, float sigma) {
    float total = 0.0;
    for (int i = -kBlurRadius; i <= kBlurRadius; ++i) {
        total += exp(-0.5 * float(i * i) / (sigma * sigma));
    }
    return exp(-0.5 * float(offset * offset) / (sigma * sigma)) / total;
}

// One axis of a separable blur; `source` is sampled at texel centres (nearest, clamped).
vec4 demoBlur(sampler2D source, vec2 pixelCentre, vec2 size, vec2 axis, float sigma) {
    vec4 sum = vec4(0.0);
    for (int i = -kBlurRadius; i <= kBlurRadius; ++i) {
        vec2 at = (pixelCentre + float(i) * axis) / size;
        sum += blurWeight(i, sigma) * textureLod(source, at, 0.0);
    }
    return sum;
}
