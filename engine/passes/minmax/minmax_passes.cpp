#include "passes/minmax/minmax_passes.hpp"

#include "core/error.hpp"
#include "passes/minmax/minmax_pass_list.hpp"

namespace vs::passes {

namespace {

// The frame's table images in the graph: as the slot's last frame left them, or, when the
// slot's images do not hold this frame's tables yet, written first by a copy from staging.
// Imported sampled by both stages: either form may read them.
struct TableImports {
    fg::ImageHandle b;       ///< B
    fg::ImageHandle second;  ///< P, or the per-column Gamma of a spot light
};

TableImports importTables(fg::FrameGraph& graph, const MinmaxState& minmax) {
    if (minmax.frame().tables() == nullptr) {
        return {};
    }
    const fg::Access& sampled = fg::access::kSampledFragment;
    const vk::Image& b = *minmax.bTable();
    const vk::Image& second = minmax.frame().textured ? *minmax.gammaColumn() : *minmax.pTable();
    const char* secondName = minmax.frame().textured ? "svd-Gamma-per-column" : "svd-P";
    if (!minmax.uploadPending()) {
        return {graph.importImage("svd-B", b.physical(), sampled, sampled),
                graph.importImage(secondName, second.physical(), sampled, sampled)};
    }
    // Written whole by the copy, so what the images held before is discarded.
    TableImports out{graph.importImage("svd-B", b.physical(), fg::access::kNone, sampled),
                     graph.importImage(secondName, second.physical(), fg::access::kNone, sampled)};
    graph.addPass("upload svd tables", fg::PassForm::Transfer,
                  [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
                      out.b = builder.write(out.b, fg::access::kTransferDst);
                      out.second = builder.write(out.second, fg::access::kTransferDst);
                      return [&minmax](fg::PassContext& ctx) {
                          minmax.recordUpload(ctx.commandBuffer());
                      };
                  });
    return out;
}

}  // namespace

fg::ImageHandle addMinmaxPasses(fg::FrameGraph& graph, const PassResources& resources,
                                const MinmaxState& minmax, const MinmaxInputs& inputs,
                                fg::ImageHandle target) {
    namespace mp = minmax_pass;
    const MinmaxCpuFrame& state = minmax.frame();
    const mp::Env env{resources, minmax};
    const MinmaxForms& forms = inputs.forms;
    const TableImports tables = importTables(graph, minmax);
    // Unshadowed, a ray is lit over its whole length: no tree to build or walk, and the
    // rectification is needed only for a spot light's T (its falloff).
    if (inputs.unshadowed && resources.shadowed) {
        fail("{}: the min-max passes: unshadowed, yet a shadow map is bound",
             resources.scene.source);
    }
    const bool walked = !inputs.unshadowed;
    mp::RectifyOutputs rectified;
    if (walked || state.textured) {
        rectified = mp::addRectify(graph, env, inputs.shadowMap, forms[MinmaxPass::Rectify]);
    }
    mp::ScatterInputs scatter{.width = inputs.width,
                              .height = inputs.height,
                              .surfaceDistance = inputs.surfaceDistance,
                              .target = target};
    if (walked) {
        scatter.tree = mp::addTree(graph, env, rectified.tree, forms[MinmaxPass::Tree]);
    }
    if (state.tables() != nullptr) {
        scatter.bTable = tables.b;
        scatter.prefix = state.textured ? mp::addPrefixSums(graph, env, rectified.t, tables.second,
                                                            forms[MinmaxPass::Prefix])
                                        : tables.second;
    }
    if (inputs.intermediates != nullptr) {
        *inputs.intermediates = {.rectified = rectified.tree,
                                 .tree = scatter.tree,
                                 .t = rectified.t,
                                 .prefix = state.textured ? scatter.prefix : fg::ImageHandle{}};
    }
    if (!walked) {
        return mp::addUnshadowedScatter(graph, env, scatter, forms[MinmaxPass::Unshadowed]);
    }
    const fg::ImageHandle walkedScatter =
        mp::addScatter(graph, env, scatter, forms[MinmaxPass::Scatter]);
    if (!state.epipolePass() && !inputs.alwaysEpipolePass) {
        return walkedScatter;
    }
    return mp::addEpipoleMarch(graph, env, inputs.surfaceDistance, inputs.shadowMap, walkedScatter,
                               forms[MinmaxPass::Epipole]);
}

}  // namespace vs::passes
