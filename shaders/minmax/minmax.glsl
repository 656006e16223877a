// Constants of the min-max method for one frame (engine/passes/minmax/minmax_uniforms.hpp
// mirrors it), and the per-pixel epipolar coordinates of engine/minmax/epipolar_setup.hpp.
layout(set = 0, binding = 5, std140) uniform Minmax {
    vec4 l;       // xyz: unit eye -> light (directional: against the light); w = D
    vec4 u1;      // xyz; w = alphaStart
    vec4 u2;      // xyz; w = alphaSpan
    vec4 grid;    // slices, columns, columnWidth, fullCircle (0/1)
    vec4 tables;  // terms, betaStart, betaEnd, betaTableSize
    vec4 march;   // epipoleAngle, short-ray threshold (< 0: none), maxIterations, fallbackSteps
    vec4 tree;    // levels, atlasWidth, directional (0/1), textured (0/1)
    vec4 lanes;   // groups (4 terms a texel), sumChannels, kernelChannels, atlasHeight
    vec4 scale;   // rgb: multiplies the sums (engine/passes/minmax/gpu_tables.hpp)
    vec4 treeLayout;  // A, B, Y: level k >= 1 starts at (A - B / 2^k, Y) (tree_atlas.hpp)
    vec4 tail;        // threshold in gamma (0: none), sigma_t max, attenuation change
    vec4 prefix;      // stride k (columns a texel of the per-row P), its width C + 1
    vec4 inverseAtlas;  // 1 / atlasWidth, 1 / atlasHeight
} mm;

const float kTwoPi = 6.28318530717959;
const int kMaxTraversal = 65536;  // the fixed loop bound; mm.march.z is below it
const int kMaxGroups = 4;       // 16 terms, four a texel
const int kMaxLaneGroups = 12;  // three channels of kMaxGroups

// Exact read of texel (x, y) of a w x h texture: nearest sampling at the texel centre.
vec4 texel(sampler2D t, float x, float y, vec2 size) {
    return textureLod(t, (vec2(x, y) + 0.5) / size, 0.0);
}

// Texel of node 0 of row 0 of the tree level whose nodes span `size` = 2^k columns
// (engine/passes/minmax/tree_atlas.hpp); `inverseSize` = 1 / size.
vec2 levelOrigin(float size, float inverseSize) {
    return size > 1.5 ? vec2(mm.treeLayout.x - mm.treeLayout.y * inverseSize, mm.treeLayout.z)
                      : vec2(0.0);
}

float rowCoordinate(float alpha) {
    float x = mod(alpha - mm.u1.w, kTwoPi);
    if (mm.grid.w < 0.5 && x > mm.u2.w) {
        x = (x - mm.u2.w) < (kTwoPi - x) ? mm.u2.w : 0.0;
    }
    return x / mm.u2.w * mm.grid.x;
}

float nearestRow(float rowCoord) {
    float r = floor(rowCoord);
    if (mm.grid.w > 0.5) {
        r = r - mm.grid.x * floor(r / mm.grid.x);
    }
    return clamp(r, 0.0, mm.grid.x - 1.0);
}

// gamma_end (point, spot) or h_end (directional) of a ray of length d.
float endCoordinate(float sinBeta, float cosBeta, float d) {
    return mm.tree.z > 0.5 ? d * sinBeta : atan(d * sinBeta, mm.l.w - d * cosBeta);
}

// minmax::tailAttenuationChange (engine/minmax/scattering_tables.hpp): how much the medium's
// attenuation changes over the part of the ray in the last mm.tail.x of gamma before pi - beta.
float tailAttenuationChange(float sinBeta, float cosBeta, float beta, float gammaFar, float far) {
    if (!(mm.tail.x > 0.0) || !(3.14159265358979 - beta - gammaFar < mm.tail.x)) {
        return 0.0;
    }
    float D = mm.l.w;
    float sCell = max(0.0, D * cosBeta + D * sinBeta / tan(mm.tail.x));
    float s = min(sCell, far);
    float pathCell = s + sqrt(max(s * s + D * D - 2.0 * s * D * cosBeta, 0.0));
    float pathFar = far + sqrt(max(far * far + D * D - 2.0 * far * D * cosBeta, 0.0));
    return mm.tail.y * max(0.0, pathFar - pathCell);
}

// Pixels ray-marched instead of traversed: near the epipole or anti-epipole, or with a
// far-plane end coordinate too short for the tables (engine/minmax/README.md).
bool marchedPixel(vec3 v) {
    float cosBeta = dot(v, mm.l.xyz);
    float sinBeta = length(cross(v, mm.l.xyz));
    float beta = atan(sinBeta, cosBeta);
    if (beta < mm.march.x || 3.14159265358979 - beta < mm.march.x) {
        return true;
    }
    float far = frame.cameraPosition.w / max(dot(v, frame.cameraForward.xyz), 1e-6);
    float end = endCoordinate(sinBeta, cosBeta, far);
    return end < mm.march.y || tailAttenuationChange(sinBeta, cosBeta, beta, end, far) > mm.tail.z;
}
