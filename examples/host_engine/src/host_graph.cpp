#include "host_graph.hpp"

#include "barriers.hpp"
#include "check.hpp"

namespace host {

namespace {

bool sameImage(const ImageInfo& a, const volshadow::ResourceDescription& r) {
    return a.width == r.width && a.height == r.height && a.format == r.format &&
           a.usage == r.usage && a.layers == r.layers && a.mipLevels == r.mipLevels &&
           a.cube == r.cube;
}

}  // namespace

const Image& HostGraph::intermediate(size_t index, const volshadow::ResourceDescription& r) {
    if (intermediates_.size() <= index) {
        intermediates_.resize(index + 1);
    }
    std::unique_ptr<Image>& image = intermediates_[index];
    if (!image || !sameImage(image->info(), r)) {
        image = std::make_unique<Image>(device_, physical_,
                                        ImageInfo{.width = r.width,
                                                  .height = r.height,
                                                  .format = r.format,
                                                  .usage = r.usage,
                                                  .layers = r.layers,
                                                  .mipLevels = r.mipLevels,
                                                  .cube = r.cube});
    }
    return *image;
}

void HostGraph::record(VkCommandBuffer cmd, const volshadow::FramePlan& plan,
                       const std::map<std::string, volshadow::ImageBinding>& hostImages) {
    using volshadow::ResourceRole;
    const size_t count = plan.resources.size();
    std::vector<volshadow::ImageBinding> bindings(count);
    std::vector<volshadow::ImageState> state(count);
    for (size_t i = 0; i < count; ++i) {
        const volshadow::ResourceDescription& r = plan.resources[i];
        switch (r.role) {
            case ResourceRole::Intermediate:
                bindings[i] = intermediate(i, r).binding();
                state[i] = {};  // its content from an earlier frame is discarded
                break;
            case ResourceRole::Persistent:
                bindings[i] = {r.image, VK_NULL_HANDLE, {}};
                state[i] = r.initial;
                break;
            case ResourceRole::Input:
            case ResourceRole::Output: {
                const auto found = hostImages.find(r.name);
                if (found == hostImages.end()) {
                    fail("the plan's resource \"" + r.name + "\" is no image this engine binds");
                }
                bindings[i] = found->second;
                state[i] = r.initial;
                break;
            }
        }
    }
    // Reads in one layout share a state; anything else waits for what came before.
    const auto transition = [&](size_t i, const volshadow::ImageState& to, bool write) {
        volshadow::ImageState& from = state[i];
        if (from.layout == to.layout && (from.access & kWriteAccesses) == 0 && !write) {
            from.stage |= to.stage;
            from.access |= to.access;
            return;
        }
        imageBarrier(cmd, bindings[i].image, plan.resources[i].format, from, to);
        from = to;
    };
    for (const volshadow::PassDescription& pass : plan.passes) {
        for (const volshadow::ResourceUse& use : pass.uses) {
            transition(use.resource, {use.stage, use.access, use.layout}, use.write);
        }
        pass.record(cmd, bindings);
    }
    for (size_t i = 0; i < count; ++i) {
        if (plan.resources[i].role != ResourceRole::Intermediate) {
            transition(i, plan.resources[i].final, false);
        }
    }
}

}  // namespace host
