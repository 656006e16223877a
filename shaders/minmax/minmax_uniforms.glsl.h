// The min-max method's uniform block, defined once for GLSL (minmax/minmax.glsl: the block
// `Minmax`, instance `mm`) and C++ (engine/passes/minmax/minmax_uniforms.hpp: struct
// MinmaxUniforms, filled by minmax_state.cpp). The includer defines VS_FLOAT(name),
// VS_VEC2(name) and VS_VEC3(name) and expands VS_MINMAX_UNIFORMS. std140: each row below is
// 16 bytes (a vec3 and a float, a vec2 and two floats, or four floats), and the C++ side
// checks every field's offset against std140's alignment. Flags are floats, 0 or 1 (the DX9
// profile's constant registers are floats). Epipolar quantities: engine/minmax/README.md.
#define VS_MINMAX_UNIFORMS                                                                         \
    VS_VEC3(l)                                                                                     \
    VS_FLOAT(lightDistance)              /* unit eye -> light (directional: against it); D */      \
        VS_VEC3(u1) VS_FLOAT(alphaStart) /* the slice frame; the rows' first alpha */              \
        VS_VEC3(u2) VS_FLOAT(alphaSpan)  /* and the arc of alpha the rows cover */                 \
        VS_FLOAT(slices) VS_FLOAT(columns) VS_FLOAT(columnWidth) VS_FLOAT(fullCircle)              \
            VS_FLOAT(terms) VS_FLOAT(betaStart) VS_FLOAT(betaEnd) VS_FLOAT(                        \
                betaTableSize) /* shortRay: the short-ray threshold in column units (< 0: none) */ \
        VS_FLOAT(epipoleAngle) VS_FLOAT(shortRay) VS_FLOAT(maxIterations) VS_FLOAT(                \
            fallbackSteps) /* levels of the tree (level 0 included); the tree atlas's width */     \
        VS_FLOAT(levels) VS_FLOAT(atlasWidth) VS_FLOAT(directional)                                \
            VS_FLOAT(textured) /* lane groups of four terms, channels summed apart, kernel         \
                                  channels (gpu_tables.hpp) */                                     \
        VS_FLOAT(groups) VS_FLOAT(sumChannels) VS_FLOAT(kernelChannels) VS_FLOAT(atlasHeight)      \
            VS_VEC3(scale) VS_FLOAT(                                                               \
                padScale) /* multiplies the sums (gpu_tables.hpp) */ /* level k >= 1 of the tree   \
                                                                        starts at (treeA - treeB / \
                                                                        2^k, 0)                    \
                                                                        (tree_atlas.hpp) */        \
        VS_FLOAT(treeA) VS_FLOAT(treeB) VS_FLOAT(padTree0)                                         \
            VS_FLOAT(padTree1) /* tail criterion: threshold in gamma (0: none), sigma_t max,        \
                                 attenuation change */                                             \
        VS_FLOAT(tailGamma) VS_FLOAT(tailSigmaT) VS_FLOAT(tailChange) VS_FLOAT(                    \
            padTail) /* per-row P of a spot light: columns a texel (k), its width C + 1 */         \
        VS_FLOAT(prefixStride) VS_FLOAT(prefixWidth) VS_FLOAT(padPrefix0) VS_FLOAT(padPrefix1)     \
            VS_VEC2(inverseAtlas) VS_FLOAT(padAtlas0)                                              \
                VS_FLOAT(padAtlas1) /* 1 / the atlas's size */ /* the columns past the knee        \
                                                                  (minmax::ColumnMapping:          \
                                                                  columnWidth is its width) */     \
        VS_FLOAT(kneeColumn) VS_FLOAT(kneeEnd) VS_FLOAT(outerColumnWidth)                       \
            VS_FLOAT(padColumns) /* epipolar sampling (minmax::RaySampleGrid; 0 columns: off), */ \
        VS_FLOAT(sampleColumns) VS_FLOAT(sampleBetaStart) VS_FLOAT(sampleBetaStep)                \
            VS_FLOAT(sampleTolerance) /* its margin in pixels */                                 \
        VS_FLOAT(sampleMargin) VS_FLOAT(padSample0) /* the epipole pass's first pixel (the       \
                                                       marched pixels' rectangle)           */ \
            VS_VEC2(marchOrigin)
