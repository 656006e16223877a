#pragma once
// The library object behind volshadow::Volumetrics: per frame slot, the constants, the
// graph of the slot's frame and the images volshadow keeps.

#include <memory>
#include <optional>
#include <vector>

#include "fg/frame_graph.hpp"
#include "fg/vulkan_backend.hpp"
#include "passes/minmax/minmax_passes.hpp"
#include "passes/pass_resources.hpp"
#include "scene/scene.hpp"
#include "vk/buffer.hpp"
#include "vk/context.hpp"
#include "vk/image.hpp"
#include "vk/pipeline.hpp"
#include "vk/pipeline_library.hpp"
#include "volshadow/volumetrics.hpp"

namespace vs::api {

class VolumetricsImpl final : public volshadow::Volumetrics {
public:
    explicit VolumetricsImpl(const volshadow::VolumetricsCreateInfo& info);
    ~VolumetricsImpl() override;

    void update(uint32_t slot, const volshadow::FrameInputs& inputs) override;
    volshadow::FramePlan plan(uint32_t slot) const override;
    void record(VkCommandBuffer commandBuffer, uint32_t slot,
                const volshadow::FrameImages& images) override;
    volshadow::FrameReport report(uint32_t slot) const override;

    /// An image of the host's in a slot's graph: its handle and the description it was
    /// imported with (the host binds the image itself at record time).
    struct Import {
        fg::ImageHandle handle;
        fg::ImageDesc desc;
    };
    struct Imports {
        Import depth, shadowMap, scatter, transmittance, color;
    };

    struct Slot {
        explicit Slot(vk::Context& context);
        vk::Buffer frameUniforms;
        vk::Buffer hostShadowUniforms;
        fg::TransientPool pool;
        scene::Scene volume;  ///< the camera, light and medium of the slot's frame
        std::unique_ptr<passes::PassResources> resources;
        std::unique_ptr<passes::MinmaxState> minmax;  ///< made by the first min-max frame
        bool minmaxFrame = false;                     ///< the slot's frame is a min-max frame
        std::unique_ptr<vk::Image> shadowMap;         ///< volshadow's layout, persistent
        /// What `shadowMap` was last resampled from, while its copy holds (contentVersion != 0).
        std::optional<volshadow::FrameInputs> shadowSource;
        std::unique_ptr<fg::FrameGraph> graph;
        Imports imports;
        volshadow::FrameInputs inputs;
        volshadow::FrameReport report;
        bool updated = false;
    };

private:
    Slot& slotFor(uint32_t index, const char* call) const;

    vk::Context context_;
    vk::PipelineLibrary pipelines_;
    vk::Sampler nearest_;
    vk::Sampler linear_;
    passes::TableCache tables_;  ///< shared by the slots: CPU data only
    std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace vs::api
