#include "fg/detail/graph.hpp"

#include <fmt/format.h>

#include "fg/detail/problems.hpp"

namespace vs::fg::detail {

std::optional<uint32_t> VersionTable::lastVersion(uint32_t id) const {
    std::optional<uint32_t> last;
    for (auto it = entries.lower_bound({id, 0}); it != entries.end() && it->first.first == id;
         ++it) {
        if (it->second.producer != kNoPass) {
            last = it->first.second;
        }
    }
    return last;
}

std::string imageLabel(const Declarations& decl, uint32_t id) {
    if (id == ImageHandle::kInvalid) {
        return "an invalid (default-constructed) image handle";
    }
    if (id >= decl.resources.size()) {
        return fmt::format("an unknown image handle (id {}, the graph has {} images)", id,
                           decl.resources.size());
    }
    return fmt::format("\"{}\"", decl.resources[id].name);
}

std::string versionLabel(const Declarations& decl, ImageHandle handle) {
    if (handle.id >= decl.resources.size()) {
        return imageLabel(decl, handle.id);
    }
    return fmt::format("\"{}\"@{}", decl.resources[handle.id].name, handle.version);
}

std::optional<uint32_t> versionUsed(const PassNode& pass, uint32_t id) {
    for (const Use& use : pass.uses) {
        if (use.handle.id == id) {
            return use.handle.version;
        }
    }
    return std::nullopt;
}

void Problems::throwIfAny() const {
    if (list_.empty()) {
        return;
    }
    if (list_.size() == 1) {
        fail("frame graph: {}", list_.front());
    }
    std::string message = fmt::format("frame graph: {} problems:", list_.size());
    for (const std::string& problem : list_) {
        message += "\n  - " + problem;
    }
    throw Error(message);
}

}  // namespace vs::fg::detail
