#include "fg/detail/validate.hpp"

#include <algorithm>
#include <map>
#include <string>

#include "fg/detail/names.hpp"

namespace vs::fg::detail {
namespace {

bool knownId(const Declarations& decl, uint32_t id) {
    return id < decl.resources.size();
}

void checkNames(const Declarations& decl, Problems& problems) {
    std::map<std::string, uint32_t> images;
    for (uint32_t id = 0; id < decl.resources.size(); ++id) {
        const ResourceNode& r = decl.resources[id];
        auto [it, inserted] = images.emplace(r.name, id);
        if (!inserted) {
            problems.add(
                "two images are called \"{}\" (ids {} and {}); messages and dumps name images, "
                "so give each a distinct name",
                r.name, it->second, id);
        }
        const ImageDesc& d = r.desc;
        if (d.width == 0 || d.height == 0 || d.mipLevels == 0 || d.layers == 0) {
            problems.add(
                "image \"{}\" has an empty size ({}x{}, {} mips, {} layers); every "
                "extent must be at least 1",
                r.name, d.width, d.height, d.mipLevels, d.layers);
        }
        if (d.cube && (d.width != d.height || d.layers % 6 != 0)) {
            problems.add(
                "cube image \"{}\" is {}x{} with {} layers; a cube is square with a "
                "multiple of 6 layers",
                r.name, d.width, d.height, d.layers);
        }
    }
    std::map<std::string, uint32_t> passes;
    for (uint32_t p = 0; p < decl.passes.size(); ++p) {
        if (!passes.emplace(decl.passes[p].name, p).second) {
            problems.add("two passes are called \"{}\"; give each pass a distinct name",
                         decl.passes[p].name);
        }
    }
}

// One pass sees one version of each image: it reads version v and may write v (producing
// v+1). Anything else is either a read of its own output or a cycle through another pass.
void checkUsesOfPass(const Declarations& decl, const PassNode& pass, Problems& problems) {
    std::map<uint32_t, const Use*> first;
    std::map<uint32_t, bool> written;
    for (const Use& use : pass.uses) {
        const uint32_t id = use.handle.id;
        if (!knownId(decl, id)) {
            problems.add(
                "pass \"{}\" {} {}; use handles returned by create(), importImage() or "
                "a write of this graph",
                pass.name, use.write ? "writes" : "reads", imageLabel(decl, id));
            continue;
        }
        auto [it, inserted] = first.emplace(id, &use);
        if (!inserted && it->second->handle.version != use.handle.version) {
            problems.add(
                "pass \"{}\" uses both {} and {}; a pass sees one version of an image (it reads "
                "version v and may write v, producing v+1): read the version it writes",
                pass.name, versionLabel(decl, it->second->handle), versionLabel(decl, use.handle));
        }
        if (use.write && written[id]) {
            problems.add("pass \"{}\" writes {} twice; declare one write per image and pass",
                         pass.name, versionLabel(decl, use.handle));
        }
        written[id] = written[id] || use.write;
    }
    // Without a write (whose layout the image enters in, the pass managing the rest) one
    // barrier can give an image only one layout.
    for (const auto& [id, use] : first) {
        if (written[id]) {
            continue;
        }
        for (const Use& other : pass.uses) {
            if (other.handle.id == id && other.access.layout != use->access.layout) {
                problems.add(
                    "pass \"{}\" reads {} in two layouts ({} as {}, {} as {}); a pass "
                    "that only reads an image sees it in one layout",
                    pass.name, versionLabel(decl, use->handle), use->access.name,
                    layoutName(use->access.layout), other.access.name,
                    layoutName(other.access.layout));
                break;
            }
        }
    }
}

}  // namespace

VersionTable validate(const Declarations& decl) {
    Problems problems;
    checkNames(decl, problems);
    for (const PassNode& pass : decl.passes) {
        checkUsesOfPass(decl, pass, problems);
    }
    checkPassRules(decl, problems);

    VersionTable table;
    for (uint32_t id = 0; id < decl.resources.size(); ++id) {
        if (decl.resources[id].imported) {
            table.entries[{id, 0}];
        }
    }
    // Producers first, so that reads can be checked against every writer whatever the order
    // in which passes were added.
    for (uint32_t p = 0; p < decl.passes.size(); ++p) {
        for (const Use& use : decl.passes[p].uses) {
            if (!use.write || !knownId(decl, use.handle.id)) {
                continue;
            }
            VersionInfo& produced = table.entries[{use.handle.id, use.handle.version + 1}];
            if (produced.producer != kNoPass && produced.producer != p) {
                problems.add(
                    "passes \"{}\" and \"{}\" both write {} (producing @{}); every write makes "
                    "a new version, so the later pass should write the version the earlier one "
                    "returns ({})",
                    decl.passes[produced.producer].name, decl.passes[p].name,
                    versionLabel(decl, use.handle), use.handle.version + 1,
                    versionLabel(decl, use.handle.next()));
                continue;
            }
            produced.producer = p;
            table.entries[{use.handle.id, use.handle.version}].writer = p;
        }
    }
    for (uint32_t p = 0; p < decl.passes.size(); ++p) {
        const PassNode& pass = decl.passes[p];
        for (const Use& use : pass.uses) {
            if (!knownId(decl, use.handle.id)) {
                continue;
            }
            const ResourceNode& r = decl.resources[use.handle.id];
            VersionInfo& info = table.entries[{use.handle.id, use.handle.version}];
            if (std::find(info.readers.begin(), info.readers.end(), p) == info.readers.end()) {
                info.readers.push_back(p);
            }
            const bool exists = info.producer != kNoPass || (r.imported && use.handle.version == 0);
            if (exists || (use.write && use.handle.version == 0)) {
                continue;
            }
            if (use.handle.version == 0) {
                problems.add(
                    "pass \"{}\" reads {}, but a transient image has no content before its "
                    "first write; write it in an earlier pass and read the version that write "
                    "returns",
                    pass.name, versionLabel(decl, use.handle));
                continue;
            }
            const std::optional<uint32_t> last = table.lastVersion(use.handle.id);
            problems.add(
                "pass \"{}\" {} {}, but no pass writes that version ({}); {} the version "
                "a write returned, or add the pass that produces it",
                pass.name, use.write ? "writes" : "reads", versionLabel(decl, use.handle),
                last ? fmt::format("the last version written is @{}", *last)
                     : std::string("no pass writes the image at all"),
                use.write ? "write" : "read");
        }
    }
    // Readers lists hold every pass that consumes a version; the writer of v consumes v too.
    for (auto& [key, info] : table.entries) {
        std::sort(info.readers.begin(), info.readers.end());
    }

    for (const ImageHandle& output : decl.outputs) {
        if (!knownId(decl, output.id)) {
            problems.add("markOutput() got {}", imageLabel(decl, output.id));
            continue;
        }
        auto it = table.entries.find({output.id, output.version});
        const bool exists = it != table.entries.end() &&
                            (it->second.producer != kNoPass ||
                             (decl.resources[output.id].imported && output.version == 0));
        if (!exists) {
            problems.add(
                "markOutput({}) names a version that no pass writes; mark the version "
                "a write returned",
                versionLabel(decl, output));
            continue;
        }
        it->second.output = true;
    }
    for (uint32_t id = 0; id < decl.resources.size(); ++id) {
        if (!decl.resources[id].imported) {
            continue;
        }
        if (std::optional<uint32_t> last = table.lastVersion(id)) {
            table.entries[{id, *last}].output = true;
        } else {
            table.entries[{id, 0}].output = true;
        }
    }
    problems.throwIfAny();
    return table;
}

}  // namespace vs::fg::detail
