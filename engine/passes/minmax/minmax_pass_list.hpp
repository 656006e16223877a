#pragma once
// The min-max method's passes, one function (and file) each, each in either form
// (minmax_forms.hpp); addMinmaxPasses (minmax_passes.cpp) chains them. Internal to
// engine/passes/minmax. Descriptors are written by the names the GLSL gives them
// (vk::ShaderWrites): the shaders' SPIR-V holds the binding numbers.

#include <cstdint>

#include "fg/frame_graph.hpp"
#include "passes/minmax/minmax_state.hpp"
#include "passes/pass_resources.hpp"
#include "vk/pipeline.hpp"

namespace vs::passes::minmax_pass {

/// What every min-max pass reads: the frame's resources and the slot's state.
struct Env {
    const PassResources& resources;
    const MinmaxState& minmax;
};

/// The tree atlas's texels: a node's two children, (min, max) each (tree_atlas.hpp).
inline constexpr VkFormat kTreeFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

/// A compute pass reading and writing one storage image (the tree levels above level 1).
extern const fg::Access kStorageReadWriteCompute;

/// Sampled reads in the stage of `form`.
const fg::Access& sampledIn(fg::PassForm form);
/// The shader of a form: "minmax/NAME.frag" or "minmax/NAME.comp".
std::string shaderFor(std::string_view name, fg::PassForm form);
/// The frame's constants ("frame") and the min-max method's ("mm"), which every pass has.
void writeUniforms(vk::ShaderWrites& writes, const Env& env);
/// The pipeline of a one-output full-screen pass (RGBA32F unless said) or of a compute shader.
const vk::Pipeline& pipelineFor(const Env& env, const std::string& shader, fg::PassForm form,
                                std::vector<VkFormat> colorFormats = {
                                    VK_FORMAT_R32G32B32A32_SFLOAT});

/// The depth image of a pixel mask (shaders/common/pixel_mask.glsl): a fragment pass marks
/// the pixels that a later full-screen fragment pass runs on, and that pass's depth test
/// passes only those, so that lavapipe skips the SIMD batches with none of them whole.
inline constexpr VkFormat kPixelMaskFormat = VK_FORMAT_D32_SFLOAT;
enum class PixelMaskUse {
    Mark,  ///< the shader's depth is every pixel's mark (test ALWAYS, written)
    Test,  ///< the triangle at depth 0 passes the pixels marked to run (LESS, not written)
};
/// The pipeline of a full-screen fragment pass over a pixel mask.
const vk::Pipeline& maskedPipelineFor(const Env& env, const std::string& shader, PixelMaskUse use,
                                      std::vector<VkFormat> colorFormats = {
                                          VK_FORMAT_R32G32B32A32_SFLOAT});

struct RectifyOutputs {
    fg::ImageHandle tree;  ///< "minmax-tree" with level 1 (S, two columns a texel) written
    fg::ImageHandle t;     ///< "rectified-T" (spot lights), else invalid
};
RectifyOutputs addRectify(fg::FrameGraph& graph, const Env& env, fg::ImageHandle shadowMap,
                          fg::PassForm form);

/// Every level of the tree above level 1 into `tree` (level 1 written); returns its last
/// version.
fg::ImageHandle addTree(fg::FrameGraph& graph, const Env& env, fg::ImageHandle tree,
                        fg::PassForm form);

/// A spot light's per-row prefix sums of Gamma_i T; returns the final table.
fg::ImageHandle addPrefixSums(fg::FrameGraph& graph, const Env& env, fg::ImageHandle t,
                              fg::ImageHandle gammaColumn, fg::PassForm form);

struct ScatterInputs {
    uint32_t width = 0;
    uint32_t height = 0;
    fg::ImageHandle surfaceDistance;
    fg::ImageHandle tree;        ///< the walk only
    fg::ImageHandle bTable;      ///< invalid for a directional light
    fg::ImageHandle prefix;      ///< P, or the per-row sums
    fg::ImageHandle target;      ///< written when valid, else a new "scatter"
    fg::ImageHandle raySamples;  ///< epipolar sampling's samples, read by the pixels' pass
};
/// The walk ("minmax scatter"); with epipolar sampling on (the frame's RaySampleGrid), the
/// walk at the samples first ("minmax ray samples", into "ray-samples") and then per pixel
/// only where the samples do not serve.
fg::ImageHandle addScatter(fg::FrameGraph& graph, const Env& env, const ScatterInputs& inputs,
                           fg::PassForm form);
/// The unshadowed frame's one pass ("minmax unshadowed scatter"); `inputs.tree` unused.
fg::ImageHandle addUnshadowedScatter(fg::FrameGraph& graph, const Env& env,
                                     const ScatterInputs& inputs, fg::PassForm form);

/// The epipole march into `scatter`'s pixels near the epipole; returns its next version.
fg::ImageHandle addEpipoleMarch(fg::FrameGraph& graph, const Env& env,
                                fg::ImageHandle surfaceDistance, fg::ImageHandle shadowMap,
                                fg::ImageHandle scatter, fg::PassForm form);

}  // namespace vs::passes::minmax_pass
