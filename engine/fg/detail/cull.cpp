#include "fg/detail/cull.hpp"

#include <fmt/format.h>
#include <algorithm>

namespace vs::fg::detail {
namespace {

std::string joinOr(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) {
        if (i > 0) {
            out += i + 1 == items.size() ? " or " : ", ";
        }
        out += items[i];
    }
    return out;
}

std::string quotedList(const Declarations& decl, const std::vector<uint32_t>& passes) {
    std::string out;
    for (size_t i = 0; i < passes.size(); ++i) {
        if (i > 0) {
            out += ", ";
        }
        out += fmt::format("\"{}\"", decl.passes[passes[i]].name);
    }
    return out;
}

// Why `pass` was culled, worked out once culling is over: which of its products nobody
// wanted at all, and which readers it had that were culled themselves.
std::string reasonFor(const Declarations& decl, const Plan& plan, uint32_t pass) {
    std::vector<std::string> unread;
    std::vector<uint32_t> culledReaders;
    for (const Use& use : decl.passes[pass].uses) {
        if (!use.write) {
            continue;
        }
        const VersionInfo* info = plan.versions.find(use.handle.next());
        if (info == nullptr || info->readers.empty()) {
            unread.push_back(versionLabel(decl, use.handle.next()));
            continue;
        }
        for (uint32_t reader : info->readers) {
            if (std::find(culledReaders.begin(), culledReaders.end(), reader) ==
                culledReaders.end()) {
                culledReaders.push_back(reader);
            }
        }
    }
    std::sort(culledReaders.begin(), culledReaders.end());
    if (unread.empty() && culledReaders.empty()) {
        return "it writes nothing and has no side effect (call sideEffect() in its setup if it "
               "does something outside the graph)";
    }
    std::string readers;
    if (culledReaders.size() == 1) {
        readers = fmt::format("its only reader {} was culled", quotedList(decl, culledReaders));
    } else if (!culledReaders.empty()) {
        readers = fmt::format("its readers {} were culled", quotedList(decl, culledReaders));
    }
    if (unread.empty()) {
        return readers;
    }
    const std::string nobody = fmt::format("no pass reads {} and {} not an output", joinOr(unread),
                                           unread.size() == 1 ? "it is" : "they are");
    return readers.empty() ? nobody : readers + "; " + nobody;
}

}  // namespace

void cull(const Declarations& decl, Plan& plan) {
    const size_t passCount = decl.passes.size();
    std::map<VersionKey, uint32_t> versionRefs;
    std::vector<uint32_t> passRefs(passCount, 0);
    for (const auto& [key, info] : plan.versions.entries) {
        versionRefs[key] = static_cast<uint32_t>(info.readers.size()) + (info.output ? 1 : 0);
        if (versionRefs[key] > 0 && info.producer != kNoPass) {
            ++passRefs[info.producer];
        }
    }
    std::vector<uint32_t> stack;
    for (uint32_t p = 0; p < passCount; ++p) {
        if (decl.passes[p].sideEffect) {
            ++passRefs[p];
        }
        if (passRefs[p] == 0) {
            stack.push_back(p);
        }
    }
    plan.alive.assign(passCount, true);
    while (!stack.empty()) {
        const uint32_t p = stack.back();
        stack.pop_back();
        plan.alive[p] = false;
        // A pass lists each image once per use; consume each version once.
        std::vector<VersionKey> consumed;
        for (const Use& use : decl.passes[p].uses) {
            const VersionKey key{use.handle.id, use.handle.version};
            if (std::find(consumed.begin(), consumed.end(), key) != consumed.end()) {
                continue;
            }
            consumed.push_back(key);
            const VersionInfo* info = plan.versions.find(use.handle);
            if (info == nullptr || --versionRefs[key] != 0 || info->producer == kNoPass) {
                continue;
            }
            if (--passRefs[info->producer] == 0) {
                stack.push_back(info->producer);
            }
        }
    }
    plan.culled.clear();
    for (uint32_t p = 0; p < passCount; ++p) {
        if (!plan.alive[p]) {
            plan.culled.push_back({p, reasonFor(decl, plan, p)});
        }
    }
}

}  // namespace vs::fg::detail
