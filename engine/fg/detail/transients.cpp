#include "fg/detail/transients.hpp"

#include <algorithm>

#include "fg/detail/access.hpp"

namespace vs::fg::detail {

void assignTransients(const Declarations& decl, Plan& plan) {
    std::vector<Transient> lives;
    std::vector<int64_t> index(decl.resources.size(), -1);
    for (uint32_t position = 0; position < plan.order.size(); ++position) {
        for (const Use& use : decl.passes[plan.order[position]].uses) {
            const uint32_t id = use.handle.id;
            if (decl.resources[id].imported) {
                continue;
            }
            if (index[id] < 0) {
                index[id] = static_cast<int64_t>(lives.size());
                lives.push_back({id, position, position, kNoSlot, 0});
            }
            Transient& t = lives[static_cast<size_t>(index[id])];
            t.last = position;
            t.usage |= usageOf(use.access);
            if (use.write) {
                t.usage |= usageOf(use.exit);
            }
        }
    }
    // `lives` is already ordered by first use, which is what greedy slot reuse needs.
    plan.slots.clear();
    plan.slotOf.assign(decl.resources.size(), kNoSlot);
    std::vector<uint32_t> slotEnd;
    for (Transient& t : lives) {
        const ImageDesc& desc = decl.resources[t.resource].desc;
        for (uint32_t s = 0; s < plan.slots.size(); ++s) {
            if (slotEnd[s] < t.first && plan.slots[s].desc == desc) {
                t.slot = s;
                break;
            }
        }
        if (t.slot == kNoSlot) {
            t.slot = static_cast<uint32_t>(plan.slots.size());
            plan.slots.push_back({desc, 0, {}});
            slotEnd.push_back(0);
        }
        Slot& slot = plan.slots[t.slot];
        slot.usage |= t.usage;
        slot.tenants.push_back(t.resource);
        slotEnd[t.slot] = t.last;
        plan.slotOf[t.resource] = t.slot;
    }
    plan.transients = std::move(lives);
}

}  // namespace vs::fg::detail
