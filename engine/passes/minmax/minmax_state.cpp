#include "passes/minmax/minmax_state.hpp"

#include <algorithm>
#include <cstring>

#include "core/error.hpp"
#include "dx9/profile.hpp"
#include "minmax/marched_pixels.hpp"
#include "passes/minmax/minmax_passes.hpp"
#include "vk/context.hpp"

namespace vs::passes {

namespace {

// What decides whether the epipole pass runs, with the thresholds the CPU widens by 1%
// (minmax/marched_pixels.hpp).
minmax::MarchedPixelQuery marchedPixelQuery(const scene::Scene& scene,
                                            const minmax::EpipolarSetup& setup,
                                            const minmax::ScatteringTables* tables,
                                            const minmax::MinmaxSettings& settings, uint32_t width,
                                            uint32_t height) {
    minmax::MarchedPixelQuery q;
    q.forward = glm::normalize(scene.camera.forward);
    q.up = scene.camera.up;
    q.yfov = scene.camera.yfov;
    q.zfar = scene.camera.zfar;
    q.width = width;
    q.height = height;
    const minmax::EpipolarFrame<double> frame = setup.frame();
    q.l = frame.l;
    q.lightDistance = frame.lightDistance;
    q.directional = frame.directional;
    q.angle = settings.epipoleAngle * 1.01;
    q.shortRay = settings.minRaySpan * setup.columnMax * 1.01;
    if (tables != nullptr) {
        // The tail criterion with a 1% wider threshold (and, in the check, a 1% lower
        // attenuation change).
        minmax::MinmaxSettings wide = settings;
        wide.tailCells *= 1.01;
        q.tailThreshold = minmax::tailThreshold(*tables, wide);
        q.sigmaT = tables->sigmaTMax;
    }
    return q;
}

MinmaxUniforms makeUniforms(const MinmaxCpuFrame& frame, const minmax::MinmaxSettings& settings) {
    const minmax::EpipolarSetup& setup = frame.setup;
    const minmax::EpipolarFrame<float> f = setup.frameFloat();
    MinmaxUniforms u{};
    u.l = f.l;
    u.lightDistance = f.lightDistance;
    u.u1 = f.u1;
    u.alphaStart = f.alphaStart;
    u.u2 = f.u2;
    u.alphaSpan = f.alphaSpan;
    u.slices = f.slices;
    u.columns = f.columns;
    u.columnWidth = f.columnMap.width;
    u.kneeColumn = f.columnMap.kneeColumn;
    u.kneeEnd = f.columnMap.kneeEnd;
    u.outerColumnWidth = f.columnMap.outerWidth;
    u.fullCircle = f.fullCircle ? 1.0f : 0.0f;
    const minmax::ScatteringTables* tables = frame.tables();
    if (tables != nullptr) {
        u.terms = float(tables->terms);
        u.betaStart = float(tables->betaStart);
        u.betaEnd = float(tables->betaEnd);
        u.betaTableSize = float(tables->betaTableSize);
    }
    u.epipoleAngle = float(settings.epipoleAngle);
    u.shortRay = frame.epipolePass() ? float(settings.minRaySpan * setup.columnMax) : -1.0f;
    u.maxIterations = float(settings.maxIterations);
    u.fallbackSteps = float(settings.fallbackSteps);
    const TreeAtlas& atlas = frame.atlas;
    if (frame.epipolePass() && tables != nullptr) {  // else tailGamma = 0: no tail criterion
        u.tailGamma = float(minmax::tailThreshold(*tables, settings));
        u.tailSigmaT = float(tables->sigmaTMax);
        u.tailChange = float(minmax::kTailAttenuationChange);
    }
    const uint32_t coarse = (setup.columns + frame.prefixStride - 1) / frame.prefixStride;
    u.prefixStride = float(frame.prefixStride);
    u.prefixWidth = float(coarse + 1);
    u.levels = float(atlas.levels);
    u.atlasWidth = float(atlas.atlasWidth);
    u.directional = setup.directional ? 1.0f : 0.0f;
    u.textured = frame.textured ? 1.0f : 0.0f;
    u.groups = 0.0f;
    u.sumChannels = 1.0f;
    u.kernelChannels = 1.0f;
    u.atlasHeight = float(atlas.atlasHeight);
    u.scale = glm::vec3(1.0f);
    if (const GpuTables* g = frame.gpuTables()) {
        u.groups = float(g->groups);
        u.sumChannels = float(g->sumChannels);
        u.kernelChannels = float(g->kernelChannels);
        u.scale = g->scale;
    }
    u.treeA = atlas.formula.x;
    u.treeB = atlas.formula.y;
    u.inverseAtlas = glm::vec2(1.0f / float(atlas.atlasWidth), 1.0f / float(atlas.atlasHeight));
    u.sampleColumns = float(frame.samples.columns);
    u.sampleBetaStart = float(frame.samples.betaStart);
    u.sampleBetaStep = float(frame.samples.betaStep);
    u.sampleTolerance = float(settings.sampleDepthTolerance);
    u.sampleMargin = float(frame.samples.margin);
    const minmax::PixelRect march = frame.epipoleRect();
    u.marchOrigin = glm::vec2(float(march.x0), float(march.y0));
    return u;
}

// The table images a set needs, in upload order: B, then P or the per-column Gamma.
struct TableLayout {
    fg::ImageDesc b, second;
    const std::vector<float>* bTexels = nullptr;
    const std::vector<float>* secondTexels = nullptr;
};

TableLayout tableLayout(const GpuTables& g, bool textured) {
    const uint32_t rows = g.kernelChannels * g.groups;
    TableLayout layout;
    layout.b = {.width = g.betaTableSize, .height = rows};
    layout.bTexels = &g.b;
    layout.second = textured ? fg::ImageDesc{.width = g.columns, .height = rows}
                             : fg::ImageDesc{.width = g.columns + 1, .height = rows};
    layout.secondTexels = textured ? &g.gammaColumn : &g.p;
    return layout;
}

constexpr VkImageUsageFlags kTableUsage =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;

// `image` as `desc`: kept when it already is, made anew otherwise. Returns whether it was.
bool ensureImage(vk::Context& context, std::unique_ptr<vk::Image>& image,
                 const fg::ImageDesc& desc) {
    if (image && image->desc() == desc) {
        return false;
    }
    image = std::make_unique<vk::Image>(context, desc, kTableUsage);
    return true;
}

size_t bytesOf(const std::vector<float>& texels) {
    return texels.size() * sizeof(float);
}

}  // namespace

MinmaxState::MinmaxState(vk::Context& context)
    : context_(context),
      uniformBuffer_(context, sizeof(MinmaxUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT) {}

MinmaxState::~MinmaxState() = default;

void MinmaxState::prepare(const scene::Scene& scene, uint32_t width, uint32_t height,
                          const minmax::MinmaxSettings& settings, TableCache& cache) {
    minmax::validateMinmaxSettings(settings);
    MinmaxCpuFrame frame;
    frame.setup = minmax::makeEpipolarSetup(scene, width, height, settings);
    const minmax::EpipolarSetup& setup = frame.setup;
    frame.textured = scene.light.type == scene::LightType::Spot;
    frame.prefixStride = frame.textured && !scene.light.texture ? kFalloffStride : 1;
    if (!setup.directional) {
        minmax::MinmaxSettings tableSettings = settings;
        if (frame.textured) {
            // minmax.terms 0 picks no more terms than the per-row sums can hold: slices x lane
            // groups (four terms each, per summed channel) <= 4096 texels (gpu_tables.hpp).
            const uint32_t channels =
                sumChannelsFor(minmax::sharesOneKernel(scene), scene.light.texture.has_value());
            const uint32_t groups = dx9::kMaxImageSide / std::max(1u, setup.slices * channels);
            tableSettings.automaticTermsCap =
                std::min(settings.automaticTermsCap, std::max(1u, 4 * groups));
        }
        const TableCache::Lookup lookup = cache.get(
            {minmax::tableInputs(scene, setup, tableSettings), scene.light.texture.has_value()});
        frame.tableSet = lookup.set;
        frame.tablesComputed = lookup.computed;
    }
    if (const GpuTables* g = frame.gpuTables()) {
        const uint32_t laneGroups = g->sumChannels * g->groups;
        if (frame.textured && setup.slices * laneGroups > dx9::kMaxImageSide) {
            failField("minmax.slices", setup.slices,
                      "with {} SVD terms a spot light's per-row tables are slices x {} lane "
                      "groups (four terms each, per colour channel when they differ) = {} texels "
                      "high, above the {} a DX9-class texture allows; lower minmax.slices or "
                      "minmax.terms",
                      frame.tables()->terms, laneGroups, setup.slices * laneGroups,
                      dx9::kMaxImageSide);
        }
    }
    frame.atlas = layoutTreeAtlas(setup.columns, setup.slices);
    frame.samples = minmax::raySampleGrid(setup, scene.camera.yfov, settings.sampleSpacing);
    const minmax::MarchedPixelQuery query =
        marchedPixelQuery(scene, setup, frame.tables(), settings, width, height);
    if (!(marchedFor_ && *marchedFor_ == query)) {
        marched_ = minmax::marchedPixelBounds(query);
        marchedFor_ = query;
    }
    frame.marchedPixels = marched_;
    frame.uniforms = makeUniforms(frame, settings);
    std::memcpy(uniformBuffer_.mapped(), &frame.uniforms, sizeof(frame.uniforms));
    frame_ = std::move(frame);
    stageTables();
}

void MinmaxState::stageTables() {
    const GpuTables* g = frame_.gpuTables();
    if (g == nullptr) {
        return;
    }
    const TableLayout layout = tableLayout(*g, frame_.textured);
    bool remade = ensureImage(context_, bTable_, layout.b);
    std::unique_ptr<vk::Image>& second = frame_.textured ? gammaColumn_ : pTable_;
    remade = ensureImage(context_, second, layout.second) || remade;
    if (remade) {
        uploaded_.reset();
    }
    if (!uploadPending() || staged_ == frame_.tableSet) {
        return;
    }
    const size_t bytes = bytesOf(*layout.bTexels) + bytesOf(*layout.secondTexels);
    if (!staging_ || staging_->size() < bytes) {
        staging_ = std::make_unique<vk::Buffer>(context_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    }
    std::memcpy(staging_->mapped(), layout.bTexels->data(), bytesOf(*layout.bTexels));
    std::memcpy(staging_->mapped() + bytesOf(*layout.bTexels), layout.secondTexels->data(),
                bytesOf(*layout.secondTexels));
    staged_ = frame_.tableSet;
}

bool MinmaxState::uploadPending() const {
    return frame_.tableSet && uploaded_ != frame_.tableSet;
}

void MinmaxState::recordUpload(VkCommandBuffer cmd) const {
    if (!frame_.tableSet || staged_ != frame_.tableSet) {
        fail("MinmaxState::recordUpload: no staged tables for this frame");
    }
    const TableLayout layout = tableLayout(*frame_.gpuTables(), frame_.textured);
    const auto copy = [&](const vk::Image& image, VkDeviceSize offset) {
        VkBufferImageCopy region{};
        region.bufferOffset = offset;
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {image.desc().width, image.desc().height, 1};
        vkCmdCopyBufferToImage(cmd, staging_->handle(), image.handle(),
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    };
    copy(*bTable_, 0);
    copy(frame_.textured ? *gammaColumn_ : *pTable_, bytesOf(*layout.bTexels));
    uploaded_ = frame_.tableSet;
}

}  // namespace vs::passes
