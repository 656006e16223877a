#pragma once
// The frame graph's internal model: what setup declared (Declarations) and what compile()
// derived from it (Plan). Each compile step lives in its own file and reads or fills one part.

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fg/frame_graph.hpp"

namespace vs::fg::detail {

inline constexpr uint32_t kNoPass = ~0u;
inline constexpr uint32_t kNoSlot = ~0u;

/// One declared use of an image by a pass. For a write, `handle` is the version written
/// (the pass produces handle.next()) and `exit` the state the pass leaves the image in.
struct Use {
    ImageHandle handle;
    Access access;
    bool write = false;
    Access exit;
};

struct PassNode {
    std::string name;
    PassForm form = PassForm::Fragment;
    std::vector<Use> uses;  ///< in declaration order
    std::vector<Attachment> attachments;
    bool sideEffect = false;
    ExecuteFn execute;
};

struct ResourceNode {
    std::string name;
    ImageDesc desc;
    bool imported = false;
    PhysicalImage physical;  ///< imported images only
    Access initial;
    Access final;
    uint32_t creator = kNoPass;  ///< the pass whose setup created a transient
};

struct Declarations {
    std::vector<PassNode> passes;
    std::vector<ResourceNode> resources;
    std::vector<ImageHandle> outputs;  ///< markOutput() calls, in order
};

/// Who produces and who consumes one version of one image. A write of version v consumes v
/// too: the pass continues the image (loads it, or writes only part of it), so it counts
/// as a reader for culling and ordering.
struct VersionInfo {
    uint32_t producer = kNoPass;
    std::vector<uint32_t> readers;  ///< distinct, in pass order
    uint32_t writer = kNoPass;      ///< the pass that writes this version (producing v+1)
    bool output = false;
};

using VersionKey = std::pair<uint32_t, uint32_t>;  ///< (image id, version)

struct VersionTable {
    std::map<VersionKey, VersionInfo> entries;

    const VersionInfo* find(ImageHandle handle) const {
        auto it = entries.find({handle.id, handle.version});
        return it == entries.end() ? nullptr : &it->second;
    }
    /// The highest version anyone produced or imported, or nullopt when none exists.
    std::optional<uint32_t> lastVersion(uint32_t id) const;
};

struct CulledPass {
    uint32_t pass;
    std::string reason;
};

struct Transient {
    uint32_t resource;
    uint32_t first;  ///< positions in Plan::order
    uint32_t last;
    uint32_t slot;
    VkImageUsageFlags usage;
};

struct Slot {
    ImageDesc desc;
    VkImageUsageFlags usage = 0;  ///< union over all tenants
    std::vector<uint32_t> tenants;
};

struct Plan {
    VersionTable versions;
    std::vector<bool> alive;                          ///< per pass
    std::vector<CulledPass> culled;                   ///< in addPass order
    std::vector<uint32_t> order;                      ///< surviving passes in run order
    std::vector<std::vector<ImageBarrier>> barriers;  ///< per entry of `order`
    std::vector<ImageBarrier> finalBarriers;
    std::vector<Transient> transients;  ///< by first use
    std::vector<Slot> slots;
    std::vector<uint32_t> slotOf;   ///< per resource, kNoSlot for imported or unallocated
    std::deque<std::string> names;  ///< storage behind composed Access::name pointers
};

/// `"name"@3`, the way every message and dump names one version of an image.
std::string versionLabel(const Declarations& decl, ImageHandle handle);
/// `"name"`, or a description of the bad id.
std::string imageLabel(const Declarations& decl, uint32_t id);
/// The pass's single use-version of image `id` (all uses name one version, see validate).
std::optional<uint32_t> versionUsed(const PassNode& pass, uint32_t id);

}  // namespace vs::fg::detail

namespace vs::fg {

struct FrameGraph::Impl {
    detail::Declarations decl;
    std::unique_ptr<detail::Plan> plan;  ///< set by a compile() that succeeded
};

}  // namespace vs::fg
