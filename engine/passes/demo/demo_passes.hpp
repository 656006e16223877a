#pragma once
// Two small passes, a procedural pattern and one axis of a separable Gaussian blur, each in
// fragment and compute form. They carry no part of the volumetric method: they exercise the
// frame graph end to end (tests/gpu) and are the worked example of docs/architecture.md.

#include <memory>
#include <string>

#include "fg/frame_graph.hpp"

namespace vs::vk {
class Context;
}

namespace vs::passes {

enum class BlurAxis { X, Y };

class DemoPasses {
public:
    explicit DemoPasses(vk::Context& context);
    ~DemoPasses();

    /// Writes the pattern into `target` (an RGBA32F image of `width` x `height`), or into a
    /// new transient image when `target` is invalid; returns the written version.
    fg::ImageHandle addPattern(fg::FrameGraph& graph, uint32_t width, uint32_t height,
                               fg::PassForm form, fg::ImageHandle target = {},
                               float frequency = 40.0f, const std::string& name = "pattern");
    /// Blurs `source` along `axis` into `target` (same size), or into a new transient image.
    fg::ImageHandle addBlur(fg::FrameGraph& graph, fg::ImageHandle source, uint32_t width,
                            uint32_t height, BlurAxis axis, fg::PassForm form,
                            fg::ImageHandle target = {}, float sigma = 2.0f);

private:
    struct Pipelines;
    std::unique_ptr<Pipelines> pipelines_;
};

}  // namespace vs::passes
