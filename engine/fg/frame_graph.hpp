#pragma once
// The frame graph: setup -> compile -> execute.
//
// Setup: passes declare, on a PassBuilder, every image they read and write with the Vulkan
// stage, access and layout of that use. Handles are versioned: a write returns the next
// version, so data flow is visible in the calling code, and a pass may even name a version
// that a pass added later produces (the order of addPass does not have to be the run order).
//
// Compile: checks the declarations (every read has a writer, one writer per version, no
// cycle, the DX9 profile for fragment-form passes), culls passes that contribute to no
// output, orders the rest, gives transient images a lifetime and a physical slot, and plans
// the synchronization2 barriers and layout transitions between passes.
//
// Execute: hands the plan to a Backend (Vulkan in engine/vk, a recording one in tests).
// Nothing in this header needs a Vulkan device.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "vk/image_types.hpp"
#include "volshadow/types.hpp"

namespace vs::fg {

/// How a pass runs. Both forms of one logical pass declare the same outputs with the same
/// formats; only the declared usage differs. Fragment-form passes obey the DX9 profile.
using PassForm = volshadow::PassForm;
using volshadow::toString;

// The image vocabulary (descriptions, accesses, physical images) is the Vulkan layer's: the
// graph plans with it and needs no device.
using ImageDesc = vk::ImageDesc;
using Access = vk::Access;
using PhysicalImage = vk::PhysicalImage;
namespace access = vk::access;

/// A versioned reference to an image of the graph. Version 0 is the image as created or
/// imported; each write produces the next version.
struct ImageHandle {
    static constexpr uint32_t kInvalid = ~0u;
    uint32_t id = kInvalid;
    uint32_t version = 0;

    bool valid() const { return id != kInvalid; }
    /// The version that the next write of this one produces.
    ImageHandle next() const { return {id, version + 1}; }
    bool operator==(const ImageHandle&) const = default;
};

enum class LoadOp { DontCare, Clear, Load };

/// How a run of the graph times its passes (runGraph). Gpu: timestamps around each pass in
/// one submission. Wall: each pass submitted alone and the CPU's clock from its submission to
/// the idle queue; on lavapipe the timestamps miss most of a fragment pass that a depth test
/// or a discard thins out (docs/results.md, "Timing"), the wall clock does not.
enum class PassClock { Gpu, Wall };

/// The clocks by name, as command lines take them and timing reports print them.
inline constexpr std::array<std::pair<std::string_view, PassClock>, 2> kPassClocks{
    {{"gpu", PassClock::Gpu}, {"wall", PassClock::Wall}}};

/// The name of `clock` in kPassClocks.
std::string_view toString(PassClock clock);
/// The clock named `name` in kPassClocks; nullopt for another name.
std::optional<PassClock> passClockNamed(std::string_view name);
/// The names of kPassClocks, for a command line's choices.
std::vector<std::string> passClockNames();

/// What a fragment-form pass renders into; the graph begins and ends dynamic rendering.
struct Attachment {
    ImageHandle image;  ///< the version written
    uint32_t slot = 0;  ///< colour location, ignored for depth
    LoadOp load = LoadOp::DontCare;
    VkClearValue clear{};
    bool depth = false;
    uint32_t level = 0;  ///< mip level rendered into
    uint32_t layer = 0;  ///< array layer (cube face) rendered into
};

class PassBuilder;
class FrameGraph;

/// What a pass's execute callback gets: its command buffer and its images.
class PassContext {
public:
    virtual ~PassContext() = default;
    virtual VkCommandBuffer commandBuffer() const = 0;
    /// The physical image behind any version of an image this pass declared.
    virtual const PhysicalImage& image(ImageHandle handle) const = 0;
};

using ExecuteFn = std::function<void(PassContext&)>;

/// Declarations of one pass, made inside its setup callback.
class PassBuilder {
public:
    /// A transient image, allocated by the graph for the frame. Returns version 0.
    ImageHandle create(const std::string& name, const ImageDesc& desc);
    /// The pass reads `handle` (that exact version) with `use`.
    void read(ImageHandle handle, const Access& use);
    /// The pass writes `handle`, producing handle.next(). `exit` is the state the pass
    /// leaves the image in when it changes it itself (a mip chain built level by level);
    /// by default it is `use`.
    [[nodiscard]] ImageHandle write(ImageHandle handle, const Access& use,
                                    std::optional<Access> exit = std::nullopt);
    /// A colour attachment of a fragment pass (render target `slot`), rendering into mip
    /// `level` and array `layer` (a cube face) of the image.
    [[nodiscard]] ImageHandle writeColor(ImageHandle handle, uint32_t slot,
                                         LoadOp load = LoadOp::DontCare,
                                         VkClearColorValue clear = {}, uint32_t level = 0,
                                         uint32_t layer = 0);
    /// The depth attachment of a raster pass.
    [[nodiscard]] ImageHandle writeDepth(ImageHandle handle, LoadOp load = LoadOp::Clear,
                                         float clearDepth = 1.0f, uint32_t layer = 0);
    /// Keeps the pass even if nothing reads what it writes (it has an effect elsewhere).
    void sideEffect();

private:
    friend class FrameGraph;
    PassBuilder(FrameGraph& graph, uint32_t pass) : graph_(graph), pass_(pass) {}
    FrameGraph& graph_;
    uint32_t pass_;
};

/// One image memory barrier of the plan, before the pass it belongs to.
struct ImageBarrier {
    uint32_t resource = 0;  ///< ImageHandle::id
    Access src;
    Access dst;
};

/// The execution side. The Vulkan one lives in engine/vk; tests use a recording one.
class Backend {
public:
    virtual ~Backend() = default;
    /// A physical image for transient slot `slot` (the same slot may serve several
    /// resources whose lifetimes do not overlap). `usage` is the union of declared uses.
    virtual PhysicalImage transient(uint32_t slot, const ImageDesc& desc,
                                    VkImageUsageFlags usage) = 0;
    virtual VkCommandBuffer commandBuffer() = 0;
    virtual void barriers(std::span<const ImageBarrier> barriers,
                          std::span<const PhysicalImage* const> images) = 0;
    virtual void beginPass(const std::string& name, PassForm form) = 0;
    virtual void beginRendering(std::span<const Attachment> attachments,
                                std::span<const PhysicalImage* const> images) = 0;
    virtual void endRendering() = 0;
    virtual void endPass(const std::string& name) = 0;
};

/// The compiled plan in plain terms, for another engine's frame graph to schedule: the images
/// the running passes use (renumbered densely) and each pass's uses, in run order.
struct PlanDescription {
    struct Resource {
        uint32_t id = 0;  ///< the ImageHandle::id it describes
        std::string name;
        ImageDesc desc;
        bool imported = false;
        PhysicalImage physical;  ///< imported images: the one imported (or rebound)
        Access initial;          ///< imported images: the states importImage() was given
        Access final;
        VkImageUsageFlags usage = 0;  ///< the union of the running passes' declared uses
    };
    struct Use {
        uint32_t resource = 0;  ///< index into `resources`
        Access access;
        bool write = false;
    };
    struct Pass {
        std::string name;
        PassForm form = PassForm::Fragment;
        std::vector<Use> uses;
    };
    std::vector<Resource> resources;
    std::vector<Pass> passes;
};

class FrameGraph {
public:
    FrameGraph();
    ~FrameGraph();
    FrameGraph(const FrameGraph&) = delete;
    FrameGraph& operator=(const FrameGraph&) = delete;

    /// An image that lives outside the graph. `initial` is its state before the frame,
    /// `final` the state the graph must leave it in (a `final` in layout UNDEFINED, such as
    /// access::kNone, asks for no final transition). Imported images are outputs: the
    /// passes that write them are kept.
    ImageHandle importImage(const std::string& name, const PhysicalImage& image,
                            const Access& initial, const Access& final);

    /// Adds a pass. `setup` runs now and declares reads and writes; it returns the
    /// callback that records the pass's commands at execute time.
    void addPass(const std::string& name, PassForm form,
                 const std::function<ExecuteFn(PassBuilder&)>& setup);

    /// Keeps the writers of `handle` alive (for example an image read back after the frame).
    void markOutput(ImageHandle handle);

    /// Validates, culls, orders and plans. Throws vs::Error naming the pass and resource.
    void compile();

    /// Records the compiled plan through `backend`. compile() must have run.
    void execute(Backend& backend);

    /// The running passes and their images, for a host's frame graph (after compile()).
    PlanDescription describePlan() const;
    /// Records the running pass at `position` (in describePlan() order) alone: its dynamic
    /// rendering and commands, none of the plan's barriers. `images` gives the physical image
    /// of each PlanDescription resource index; the backend's transient() is not called.
    void executePass(size_t position, Backend& backend, std::span<const PhysicalImage> images);
    /// Puts another physical image behind an imported one (the same description), so that a
    /// compiled plan can run on the images a host binds each frame. Keeps the plan.
    void rebindImport(ImageHandle image, const PhysicalImage& physical);

    /// The compiled plan: passes that run in order with their barriers, culled passes and
    /// why, transients with their lifetimes and slots.
    std::string dumpText() const;
    /// The same as Graphviz DOT.
    std::string dumpDot() const;

    /// Names of the passes that run, in order (after compile()).
    std::vector<std::string> orderedPasses() const;
    /// Names of the culled passes (after compile()).
    std::vector<std::string> culledPasses() const;

    /// Whether a compile() succeeded since the last change to the declarations.
    bool isCompiled() const;
    /// The barriers recorded before pass `pass` runs (after compile()); throws vs::Error when
    /// no running pass has that name.
    const std::vector<ImageBarrier>& barriersBefore(const std::string& pass) const;
    /// The barriers after the last pass that leave imported images in their final state.
    const std::vector<ImageBarrier>& finalBarriers() const;
    /// Why pass `pass` was culled (after compile()); empty when it runs.
    std::string cullReason(const std::string& pass) const;
    /// The transient slot of image `image` (after compile()); nullopt for imported images and
    /// transients that no running pass uses.
    std::optional<uint32_t> transientSlot(ImageHandle image) const;
    /// The name `id` (an ImageHandle::id, e.g. ImageBarrier::resource) was created with.
    const std::string& imageName(uint32_t id) const;

    struct Impl;

private:
    friend class PassBuilder;
    std::unique_ptr<Impl> impl_;
};

}  // namespace vs::fg
