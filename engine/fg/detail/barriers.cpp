#include "fg/detail/barriers.hpp"

#include <algorithm>
#include <optional>

#include "fg/detail/access.hpp"

namespace vs::fg::detail {
namespace {

// What the barrier planner knows about one physical image.
//
// A layout transition is a write made by the barrier, ordered only before that barrier's
// destination stages. So after a read that changed the layout, later barriers must chain
// on the reader's stages too: they go into writeStages (this is also how synchronization
// validation models transitions).
struct Tracked {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 writeStages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 writeAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 readStages = VK_PIPELINE_STAGE_2_NONE;
    std::vector<Access> visible;  ///< what the last write was made visible to
    std::vector<std::string> writeNames;
    std::vector<std::string> readNames;
    uint32_t tenant = ImageHandle::kInvalid;  ///< transient slots: the resource in it
};

// All uses of one image by one pass, as the single barrier before the pass sees them.
struct Merged {
    uint32_t resource;
    Access dst;
    bool writes = false;
    Access writeUse;
    Access exit;
    std::vector<std::string> names;
};

void addName(std::vector<std::string>& names, const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
        names.push_back(name);
    }
}

const char* intern(Plan& plan, const std::vector<std::string>& parts) {
    if (parts.empty()) {
        return access::kNone.name;
    }
    std::string joined;
    for (const std::string& part : parts) {
        joined += (joined.empty() ? "" : "+") + part;
    }
    plan.names.push_back(std::move(joined));
    return plan.names.back().c_str();
}

std::vector<Merged> mergeUses(const PassNode& pass) {
    std::vector<Merged> merged;
    for (const Use& use : pass.uses) {
        auto it = std::find_if(merged.begin(), merged.end(),
                               [&](const Merged& m) { return m.resource == use.handle.id; });
        if (it == merged.end()) {
            merged.push_back({use.handle.id, use.access, false, {}, {}, {}});
            it = merged.end() - 1;
        } else {
            it->dst.stage |= use.access.stage;
            it->dst.access |= use.access.access;
        }
        addName(it->names, use.access.name);
        if (use.write) {
            // The pass manages the layouts of what it reads from an image it also writes
            // (a mip chain), so the image enters the pass in the write's layout.
            it->writes = true;
            it->dst.layout = use.access.layout;
            it->writeUse = use.access;
            it->exit = use.exit;
        }
    }
    return merged;
}

std::optional<ImageBarrier> planUse(Plan& plan, const Tracked& s, uint32_t resource,
                                    const Access& dst, bool writes) {
    const bool layoutChange = s.layout != dst.layout;
    ImageBarrier barrier{resource, {}, dst};
    barrier.src.layout = s.layout;
    barrier.src.access = s.writeAccess;
    if (!writes && !layoutChange) {
        const bool seen = std::any_of(s.visible.begin(), s.visible.end(),
                                      [&](const Access& v) { return covers(v, dst); });
        if ((dst.stage == 0 && dst.access == 0) || (s.writeStages == 0 && s.writeAccess == 0) ||
            seen) {
            return std::nullopt;
        }
        barrier.src.stage = s.writeStages;
        barrier.src.name = intern(plan, s.writeNames);
        return barrier;
    }
    // A write or a transition must also wait for the reads since the last write.
    barrier.src.stage = s.writeStages | s.readStages;
    if (!layoutChange && barrier.src.stage == 0 && barrier.src.access == 0) {
        return std::nullopt;
    }
    std::vector<std::string> names = s.writeNames;
    for (const std::string& name : s.readNames) {
        addName(names, name);
    }
    barrier.src.name = intern(plan, names);
    return barrier;
}

void applyRead(Tracked& s, const Access& dst, bool barrier) {
    if (s.layout != dst.layout) {
        s.writeStages |= dst.stage;
        addName(s.writeNames, dst.name);
        s.visible = {dst};
        s.readStages = dst.stage;
        s.readNames = {dst.name};
        s.layout = dst.layout;
        return;
    }
    if (barrier) {
        s.visible.push_back(dst);
    }
    s.readStages |= dst.stage;
    addName(s.readNames, dst.name);
}

void applyWrite(Tracked& s, const Access& use, const Access& exit) {
    s.layout = exit.layout;
    s.readNames.clear();
    if (exit.writes()) {
        s.writeStages = exit.stage;
        s.writeAccess = exit.access & kWriteAccessMask;
        s.readStages = VK_PIPELINE_STAGE_2_NONE;
        s.visible.clear();
        s.writeNames = {exit.name};
        return;
    }
    // The pass left the image readable by `exit` itself (its own last barrier), so `exit`
    // has seen the write and later barriers chain on its stages.
    s.writeStages = use.stage | exit.stage;
    s.writeAccess = use.access & kWriteAccessMask;
    s.readStages = exit.stage;
    s.visible = {exit};
    s.writeNames = {use.name};
    addName(s.writeNames, exit.name);
    s.readNames = {exit.name};
}

Tracked importedState(const ResourceNode& r) {
    Tracked s;
    s.layout = r.initial.layout;
    if (r.initial.writes()) {
        s.writeStages = r.initial.stage;
        s.writeAccess = r.initial.access & kWriteAccessMask;
        s.writeNames = {r.initial.name};
    } else if (r.initial.stage != 0) {
        s.readStages = r.initial.stage;
        s.readNames = {r.initial.name};
        s.visible = {r.initial};
    }
    return s;
}

}  // namespace

void planBarriers(const Declarations& decl, Plan& plan) {
    const size_t imageCount = decl.resources.size();
    std::vector<Tracked> states(imageCount + plan.slots.size());
    for (uint32_t id = 0; id < imageCount; ++id) {
        if (decl.resources[id].imported) {
            states[id] = importedState(decl.resources[id]);
        }
    }
    plan.barriers.assign(plan.order.size(), {});
    for (size_t position = 0; position < plan.order.size(); ++position) {
        for (const Merged& m : mergeUses(decl.passes[plan.order[position]])) {
            Tracked* s = &states[m.resource];
            if (!decl.resources[m.resource].imported) {
                s = &states[imageCount + plan.slotOf[m.resource]];
                if (s->tenant != m.resource) {
                    // A new tenant discards the slot's contents but must still wait for
                    // the previous tenant's last uses.
                    s->tenant = m.resource;
                    s->layout = VK_IMAGE_LAYOUT_UNDEFINED;
                    s->visible.clear();
                }
            }
            Access dst = m.dst;
            dst.name = m.names.size() == 1 ? dst.name : intern(plan, m.names);
            const std::optional<ImageBarrier> barrier =
                planUse(plan, *s, m.resource, dst, m.writes);
            if (barrier) {
                plan.barriers[position].push_back(*barrier);
            }
            if (m.writes) {
                applyWrite(*s, m.writeUse, m.exit);
            } else {
                applyRead(*s, dst, barrier.has_value());
            }
        }
    }
    plan.finalBarriers.clear();
    for (uint32_t id = 0; id < imageCount; ++id) {
        const ResourceNode& r = decl.resources[id];
        if (!r.imported || r.final.layout == VK_IMAGE_LAYOUT_UNDEFINED) {
            continue;  // no final state asked for
        }
        const Tracked& s = states[id];
        if (s.layout == r.final.layout && s.readStages == 0 && s.writeStages == r.final.stage &&
            s.writeAccess == (r.final.access & kWriteAccessMask)) {
            continue;  // last written exactly as `final` says, nothing to make visible
        }
        if (std::optional<ImageBarrier> barrier =
                planUse(plan, states[id], id, r.final, r.final.writes())) {
            plan.finalBarriers.push_back(*barrier);
        }
    }
}

}  // namespace vs::fg::detail
