#include <fmt/format.h>

#include "fg/detail/dump.hpp"
#include "fg/detail/names.hpp"

namespace vs::fg::detail {
namespace {

std::string accessText(const Access& a) {
    return fmt::format("{} {}", a.name, layoutName(a.layout));
}

std::string attachmentText(const PassNode& pass, const Use& use) {
    for (const Attachment& a : pass.attachments) {
        if (a.image == use.handle) {
            std::string where;
            if (a.level != 0 || a.layer != 0) {
                where = fmt::format(", level {} layer {}", a.level, a.layer);
            }
            return a.depth ? fmt::format("  [depth, {}{}]", loadOpName(a.load), where)
                           : fmt::format("  [color {}, {}{}]", a.slot, loadOpName(a.load), where);
        }
    }
    return {};
}

std::string useText(const Declarations& decl, const PassNode& pass, const Use& use) {
    if (!use.write) {
        return fmt::format("  read  {}  {}\n", versionLabel(decl, use.handle),
                           accessText(use.access));
    }
    std::string line = fmt::format("  write {} -> @{}  {}", versionLabel(decl, use.handle),
                                   use.handle.version + 1, accessText(use.access));
    if (!(use.exit == use.access)) {
        line += fmt::format("  exit {}", accessText(use.exit));
    }
    return line + attachmentText(pass, use) + "\n";
}

std::vector<std::string> outputs(const Declarations& decl, const Plan& plan) {
    std::vector<std::string> list;
    for (const auto& [key, info] : plan.versions.entries) {
        if (info.output) {
            list.push_back(versionLabel(decl, {key.first, key.second}));
        }
    }
    return list;
}

}  // namespace

std::string barrierText(const Declarations& decl, const ImageBarrier& b) {
    return fmt::format("{} {} -> {}  {}:{} -> {}:{}", imageLabel(decl, b.resource),
                       layoutName(b.src.layout), layoutName(b.dst.layout), stageNames(b.src.stage),
                       accessNames(b.src.access), stageNames(b.dst.stage),
                       accessNames(b.dst.access));
}

std::string dumpText(const Declarations& decl, const Plan* plan) {
    if (plan == nullptr) {
        return fmt::format("frame graph: not compiled ({} passes, {} images declared)\n",
                           decl.passes.size(), decl.resources.size());
    }
    size_t imported = 0;
    for (const ResourceNode& r : decl.resources) {
        imported += r.imported ? 1 : 0;
    }
    size_t barrierCount = 0;
    for (const auto& list : plan->barriers) {
        barrierCount += list.size();
    }
    std::string out = fmt::format(
        "frame graph: {} passes ({} run, {} culled), {} images ({} imported, {} transient: {} "
        "allocated in {} slots), {} barriers + {} final\n",
        decl.passes.size(), plan->order.size(), plan->culled.size(), decl.resources.size(),
        imported, decl.resources.size() - imported, plan->transients.size(), plan->slots.size(),
        barrierCount, plan->finalBarriers.size());
    const std::vector<std::string> outs = outputs(decl, *plan);
    out += "outputs";
    for (size_t i = 0; i < outs.size(); ++i) {
        out += (i == 0 ? " " : ", ") + outs[i];
    }
    out += outs.empty() ? " (none)\n" : "\n";

    for (size_t position = 0; position < plan->order.size(); ++position) {
        const PassNode& pass = decl.passes[plan->order[position]];
        out += fmt::format("pass {} \"{}\" {}{}\n", position, pass.name, toString(pass.form),
                           pass.sideEffect ? " side-effect" : "");
        for (const Use& use : pass.uses) {
            out += useText(decl, pass, use);
        }
        for (const ImageBarrier& b : plan->barriers[position]) {
            out += "  barrier " + barrierText(decl, b) + "\n";
        }
    }

    out += "culled\n";
    for (const CulledPass& c : plan->culled) {
        out += fmt::format("  \"{}\" {}: {}\n", decl.passes[c.pass].name,
                           toString(decl.passes[c.pass].form), c.reason);
    }
    if (plan->culled.empty()) {
        out += "  (none)\n";
    }

    out += "imported\n";
    for (const ResourceNode& r : decl.resources) {
        if (r.imported) {
            out += fmt::format("  \"{}\" {}  initial {}  final {}\n", r.name, descText(r.desc),
                               accessText(r.initial), accessText(r.final));
        }
    }
    if (imported == 0) {
        out += "  (none)\n";
    }

    out += "transients\n";
    for (const Transient& t : plan->transients) {
        out +=
            fmt::format("  \"{}\" {}  usage {}  lifetime [{}, {}]  slot {}\n",
                        decl.resources[t.resource].name, descText(decl.resources[t.resource].desc),
                        usageNames(t.usage), t.first, t.last, t.slot);
    }
    bool anyTransient = !plan->transients.empty();
    for (uint32_t id = 0; id < decl.resources.size(); ++id) {
        const ResourceNode& r = decl.resources[id];
        if (!r.imported && plan->slotOf[id] == kNoSlot) {
            out += fmt::format("  \"{}\" {}  not allocated: no running pass uses it\n", r.name,
                               descText(r.desc));
            anyTransient = true;
        }
    }
    if (!anyTransient) {
        out += "  (none)\n";
    }

    out += "final barriers\n";
    for (const ImageBarrier& b : plan->finalBarriers) {
        out += "  barrier " + barrierText(decl, b) + "\n";
    }
    if (plan->finalBarriers.empty()) {
        out += "  (none)\n";
    }
    return out;
}

}  // namespace vs::fg::detail
