#include <fmt/format.h>

#include "fg/detail/dump.hpp"

namespace vs::fg::detail {
namespace {

// Text inside a double-quoted DOT string.
std::string escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        out += c;
    }
    return out;
}

std::string passNode(uint32_t pass) {
    return fmt::format("pass{}", pass);
}
std::string versionNode(VersionKey key) {
    return fmt::format("img{}_v{}", key.first, key.second);
}

// A version gets a node when it has content: a pass wrote it, or it was imported.
bool hasNode(const Declarations& decl, VersionKey key, const VersionInfo& info) {
    return info.producer != kNoPass || (key.second == 0 && decl.resources[key.first].imported);
}

}  // namespace

std::string dumpDot(const Declarations& decl, const Plan* plan) {
    std::string out = "digraph frame_graph {\n  rankdir=LR;\n";
    out += "  node [fontname=\"Helvetica\", fontsize=10];\n";
    out += "  edge [fontname=\"Helvetica\", fontsize=9];\n";
    if (plan == nullptr) {
        return out + "  uncompiled [shape=note, label=\"not compiled\"];\n}\n";
    }
    std::vector<int64_t> position(decl.passes.size(), -1);
    for (size_t i = 0; i < plan->order.size(); ++i) {
        position[plan->order[i]] = static_cast<int64_t>(i);
    }
    for (uint32_t p = 0; p < decl.passes.size(); ++p) {
        const PassNode& pass = decl.passes[p];
        if (position[p] < 0) {
            std::string reason;
            for (const CulledPass& c : plan->culled) {
                if (c.pass == p) {
                    reason = c.reason;
                }
            }
            out += fmt::format(
                "  {} [shape=box, style=dashed, color=grey50, fontcolor=grey50, "
                "label=\"{} ({})\\nculled: {}\", tooltip=\"{}\"];\n",
                passNode(p), escape(pass.name), toString(pass.form), escape(reason),
                escape(reason));
            continue;
        }
        // Barriers run before the pass, so they are listed in its box.
        std::string label =
            escape(fmt::format("#{} {} ({})", position[p], pass.name, toString(pass.form))) + "\\l";
        for (const ImageBarrier& b : plan->barriers[static_cast<size_t>(position[p])]) {
            label += escape("barrier " + barrierText(decl, b)) + "\\l";
        }
        out += fmt::format("  {} [shape=box, label=\"{}\"];\n", passNode(p), label);
    }
    for (const auto& [key, info] : plan->versions.entries) {
        if (!hasNode(decl, key, info)) {
            continue;
        }
        const ResourceNode& r = decl.resources[key.first];
        bool live = info.producer != kNoPass && position[info.producer] >= 0;
        for (uint32_t reader : info.readers) {
            live = live || position[reader] >= 0;
        }
        std::string style = r.imported ? ", penwidth=2" : "";
        if (info.output) {
            style += ", peripheries=2";
        }
        if (!live) {
            style += ", color=grey50, fontcolor=grey50";
        }
        out += fmt::format("  {} [shape=ellipse, label=\"{}@{}\"{}];\n", versionNode(key),
                           escape(r.name), key.second, style);
    }
    for (uint32_t p = 0; p < decl.passes.size(); ++p) {
        const std::string dead = position[p] < 0 ? ", style=dashed, color=grey50" : "";
        for (const Use& use : decl.passes[p].uses) {
            const VersionKey in{use.handle.id, use.handle.version};
            const VersionInfo* info = plan->versions.find(use.handle);
            const bool inNode = info != nullptr && hasNode(decl, in, *info);
            if (!use.write) {
                if (inNode) {
                    out += fmt::format("  {} -> {} [label=\"{}\"{}];\n", versionNode(in),
                                       passNode(p), escape(use.access.name), dead);
                }
                continue;
            }
            // A write continues the version it was given: a dotted edge, so that chains of
            // writes to one image read as one line.
            if (inNode) {
                out += fmt::format("  {} -> {} [style=dotted{}];\n", versionNode(in), passNode(p),
                                   dead.empty() ? "" : ", color=grey50");
            }
            out += fmt::format("  {} -> {} [label=\"{}\"{}];\n", passNode(p),
                               versionNode({use.handle.id, use.handle.version + 1}),
                               escape(use.access.name), dead);
        }
    }
    if (!plan->finalBarriers.empty()) {
        out += "  final [shape=note, label=\"after the last pass\"];\n";
        for (const ImageBarrier& b : plan->finalBarriers) {
            const std::optional<uint32_t> last = plan->versions.lastVersion(b.resource);
            out += fmt::format("  {} -> final [style=dashed, label=\"{}\"];\n",
                               versionNode({b.resource, last.value_or(0)}),
                               escape(barrierText(decl, b)));
        }
    }
    return out + "}\n";
}

}  // namespace vs::fg::detail
