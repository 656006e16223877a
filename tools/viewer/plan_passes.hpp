#pragma once
// volshadow's passes of one frame (Volumetrics::plan, way (a) of docs/integration.md) as
// passes of the viewer's own frame graph, which places every barrier between them and the
// viewer's passes and times each one. The plan's intermediates are the host's to allocate:
// they come from a pool kept per frame slot.

#include <map>
#include <string>
#include <vector>

#include "fg/frame_graph.hpp"
#include "fg/vulkan_backend.hpp"
#include "volshadow/frame_plan.hpp"

namespace vs::viewer {

/// A frame slot's copy of the plan and the images bound to its resources. The graph's passes
/// read it when they run, so a compiled graph outlives the plan it was built from as long as
/// the next plan has the same shape (planShape()).
struct PlanFrame {
    explicit PlanFrame(vk::Context& context) : intermediates(context) {}
    volshadow::FramePlan plan;
    std::vector<volshadow::ImageBinding> bindings;
    fg::TransientPool intermediates;
    /// The graph's imports of the plan's persistent images, by resource index (invalid for
    /// the others): volshadow may make these anew from frame to frame (its tables).
    std::vector<fg::ImageHandle> persistentImports;
};

/// The plan's resources and passes in words (names, roles, formats, sizes, uses): equal for
/// two plans whose passes one compiled graph can run (after rebindPersistent()).
std::string planShape(const volshadow::FramePlan& plan);

/// Binds `frame.plan`'s resources: the host's images by name from `hostImages` ("host-depth",
/// "host-scatter", ...), intermediates from the frame's pool, persistent images as named.
void bindPlan(PlanFrame& frame, const std::map<std::string, fg::PhysicalImage>& hostImages);

/// Adds the plan's passes to `graph`. `hostHandles` are the graph's handles of the host's
/// images (the versions the plan's passes first read), by the plan's names; they are updated
/// to the versions the passes leave. bindPlan() must have run on `frame`.
void addPlanPasses(fg::FrameGraph& graph, PlanFrame& frame,
                   std::map<std::string, fg::ImageHandle>& hostHandles);

/// Puts this frame's persistent images behind a graph built for an earlier plan of the same
/// shape.
void rebindPersistent(fg::FrameGraph& graph, const PlanFrame& frame);

}  // namespace vs::viewer
