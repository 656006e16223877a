#pragma once
// The min-max method's state for one frame slot (a frame in flight): what the CPU computed
// for the slot's current frame, and the GPU objects kept across its frames: the uniform
// buffer, the table images and the staging buffer they are uploaded from. Nothing is made
// per frame: buffers and images are (re)made only when their size changes, the SVD tables
// come from a TableCache keyed on exactly their inputs, and a changed table set is copied
// into the slot's images by a transfer pass in the frame's own command buffer (no blocking
// submit). prepare() writes the slot's host-visible buffers, so it must not run while the
// GPU still executes the slot's previous frame: the host's usual per-slot fence wait.

#include <cstdint>
#include <memory>
#include <optional>

#include "minmax/epipolar_setup.hpp"
#include "minmax/marched_pixels.hpp"
#include "minmax/minmax_settings.hpp"
#include "minmax/ray_samples.hpp"
#include "passes/minmax/minmax_uniforms.hpp"
#include "passes/minmax/table_cache.hpp"
#include "passes/minmax/tree_atlas.hpp"
#include "scene/scene.hpp"
#include "vk/buffer.hpp"
#include "vk/image.hpp"

namespace vs::vk {
class Context;
}

namespace vs::passes {

/// What the CPU computed for a frame.
struct MinmaxCpuFrame {
    minmax::EpipolarSetup setup;
    std::shared_ptr<const TableSet> tableSet;  ///< point and spot lights
    MinmaxUniforms uniforms{};
    bool textured = false;      ///< spot light: per-row prefix sums of Gamma_i T
    uint32_t prefixStride = 1;  ///< columns a texel of the per-row sums (kFalloffStride)
    /// The pixels ray-marched instead of traversed, as their rectangle
    /// (minmax::marchedPixelBounds); empty: none.
    minmax::PixelRect marchedPixels;
    TreeAtlas atlas;                ///< where S and each tree level sit
    bool tablesComputed = false;    ///< the tables were made for this frame, not cached
    minmax::RaySampleGrid samples;  ///< epipolar sampling's grid (0 columns: a walk per pixel)

    const minmax::ScatteringTables* tables() const {
        return tableSet ? &tableSet->tables : nullptr;
    }
    const GpuTables* gpuTables() const { return tableSet ? &tableSet->gpu : nullptr; }
    /// Some pixel is ray-marched instead of traversed: the epipole pass runs.
    bool epipolePass() const { return !marchedPixels.empty(); }
    /// The pixels the epipole pass runs over: the marched pixels' rectangle, or the whole
    /// image where none is marched (a graph that keeps the pass, --no-effect-culling).
    minmax::PixelRect epipoleRect() const {
        return epipolePass() ? marchedPixels : minmax::PixelRect{0, 0, setup.width, setup.height};
    }
};

class MinmaxState {
public:
    explicit MinmaxState(vk::Context& context);
    ~MinmaxState();
    MinmaxState(const MinmaxState&) = delete;
    MinmaxState& operator=(const MinmaxState&) = delete;

    /// The CPU share of a frame: the epipolar setup, the tables (from `cache`), the uniforms
    /// (written to the slot's buffer), and the staging of tables the slot's images do not
    /// hold yet. Throws vs::Error for settings out of range (naming the field).
    void prepare(const scene::Scene& scene, uint32_t width, uint32_t height,
                 const minmax::MinmaxSettings& settings, TableCache& cache);

    const MinmaxCpuFrame& frame() const { return frame_; }
    VkBuffer uniformBuffer() const { return uniformBuffer_.handle(); }

    /// The slot's table images: B, and P (untextured) or the per-column Gamma (textured).
    const vk::Image* bTable() const { return bTable_.get(); }
    const vk::Image* pTable() const { return pTable_.get(); }
    const vk::Image* gammaColumn() const { return gammaColumn_.get(); }

    /// The frame's tables are not in the images yet: its graph copies them first.
    bool uploadPending() const;
    /// Records the copy of the staged tables into the table images, which must be in
    /// TRANSFER_DST_OPTIMAL; from then on the images hold the frame's tables. Called by the
    /// upload pass's record function (so a graph built but never recorded uploads nothing).
    void recordUpload(VkCommandBuffer cmd) const;

private:
    void stageTables();

    vk::Context& context_;
    MinmaxCpuFrame frame_;
    vk::Buffer uniformBuffer_;
    std::unique_ptr<vk::Buffer> staging_;
    std::shared_ptr<const TableSet> staged_;  ///< what staging_ holds
    /// What the images hold, once an upload was recorded. Kept alive, so that a new set is
    /// never mistaken for an old one at the same address.
    mutable std::shared_ptr<const TableSet> uploaded_;
    std::unique_ptr<vk::Image> bTable_, pTable_, gammaColumn_;
    /// The pixels the epipole pass marches, for the query they were found for: kept while
    /// the camera, the light and the thresholds stand still.
    std::optional<minmax::MarchedPixelQuery> marchedFor_;
    minmax::PixelRect marched_;
};

}  // namespace vs::passes
