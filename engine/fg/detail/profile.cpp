// The DX9 profile (../shared/design/dx9-profile.md) as the graph enforces it, plus the
// attachment rules dynamic rendering needs from every pass.

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "dx9/profile.hpp"
#include "fg/detail/access.hpp"
#include "fg/detail/names.hpp"
#include "fg/detail/validate.hpp"

namespace vs::fg::detail {
namespace {

constexpr const char* kAllowedColorFormats =
    "R8G8B8A8_UNORM/SRGB, B8G8R8A8_UNORM/SRGB, R16_SFLOAT, R16G16_SFLOAT, R16G16B16A16_SFLOAT, "
    "R32_SFLOAT, "
    "R32G32_SFLOAT, R32G32B32A32_SFLOAT";

void checkFragmentUse(const Declarations& decl, const PassNode& pass, const Use& use,
                      Problems& problems) {
    const ResourceNode& r = decl.resources[use.handle.id];
    const std::string what = versionLabel(decl, use.handle);
    const VkFormat format = r.desc.format;
    for (const Access* a : {&use.access, &use.exit}) {
        if (a == &use.exit && (!use.write || use.exit == use.access)) {
            continue;
        }
        if ((a->stage & kNonDx9StageMask) != 0) {
            problems.add(
                "fragment pass \"{}\" uses {} in stage {}, which the DX9 profile does "
                "not have (vertex and fragment only); make it a compute pass",
                pass.name, what, stageNames(a->stage & kNonDx9StageMask));
        }
        if ((a->access & kStorageAccessMask) != 0) {
            problems.add(
                "fragment pass \"{}\" {} {} with storage access ({}); the DX9 profile only "
                "samples textures and writes colour and depth attachments: use a compute pass "
                "or render to a colour attachment",
                pass.name, use.write ? "writes" : "reads", what,
                accessNames(a->access & kStorageAccessMask));
        } else if (use.write && a->layout == VK_IMAGE_LAYOUT_GENERAL) {
            problems.add(
                "fragment pass \"{}\" writes {} in layout GENERAL, which means storage-image "
                "access; the DX9 profile writes only colour and depth attachments",
                pass.name, what);
        }
    }
    if (use.write && (use.access.access & VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT) != 0 &&
        !dx9::isColorFormatAllowed(format)) {
        problems.add(
            "fragment pass \"{}\" renders to {} of format {}, which the DX9 profile "
            "does not have; use one of {}",
            pass.name, what, formatName(format), kAllowedColorFormats);
    }
    if (use.write && (use.access.access & VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT) != 0 &&
        !dx9::isDepthFormat(format)) {
        problems.add(
            "fragment pass \"{}\" uses {} of format {} as depth attachment; give it a "
            "depth format (D16_UNORM, D32_SFLOAT, ...)",
            pass.name, what, formatName(format));
    }
    if (!use.write &&
        (use.access.access & (VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT)) !=
            0 &&
        !dx9::isColorFormatAllowed(format) && !dx9::isDepthFormat(format)) {
        problems.add(
            "fragment pass \"{}\" samples {} of format {}, which the DX9 profile does "
            "not have (no integer formats); use one of {} or a depth format",
            pass.name, what, formatName(format), kAllowedColorFormats);
    }
}

using Extent = std::pair<uint32_t, uint32_t>;

// The size rendered: the attachment's mip level of its image.
Extent extentOf(const Declarations& decl, const Attachment& a) {
    const ImageDesc& desc = decl.resources[a.image.id].desc;
    return {std::max(1u, desc.width >> a.level), std::max(1u, desc.height >> a.level)};
}

void checkAttachments(const Declarations& decl, const PassNode& pass, Problems& problems) {
    if (pass.attachments.empty()) {
        return;
    }
    if (pass.form == PassForm::Compute) {
        problems.add(
            "compute pass \"{}\" declares {} attachment(s) (first: {}); a compute pass "
            "writes images with write(), attachments belong to fragment passes",
            pass.name, pass.attachments.size(), versionLabel(decl, pass.attachments.front().image));
        return;
    }
    std::map<uint32_t, const Attachment*> colors;
    const Attachment* depth = nullptr;
    const Attachment* sized = nullptr;
    for (const Attachment& a : pass.attachments) {
        if (a.image.id >= decl.resources.size()) {
            continue;  // reported by validate
        }
        const ImageDesc& desc = decl.resources[a.image.id].desc;
        if (a.level >= desc.mipLevels || a.layer >= desc.layers) {
            problems.add(
                "fragment pass \"{}\" renders to level {} layer {} of {}, which has {} "
                "level(s) and {} layer(s)",
                pass.name, a.level, a.layer, versionLabel(decl, a.image), desc.mipLevels,
                desc.layers);
            continue;
        }
        if (sized != nullptr) {
            const Extent size = extentOf(decl, *sized);
            const Extent other = extentOf(decl, a);
            if (size != other) {
                problems.add(
                    "fragment pass \"{}\" renders to {} ({}x{}) and {} ({}x{}); all "
                    "attachments of a pass must have one size",
                    pass.name, versionLabel(decl, sized->image), size.first, size.second,
                    versionLabel(decl, a.image), other.first, other.second);
            }
        } else {
            sized = &a;
        }
        if (a.depth) {
            if (depth != nullptr) {
                problems.add(
                    "fragment pass \"{}\" has two depth attachments, {} and {}; a pass "
                    "renders to at most one",
                    pass.name, versionLabel(decl, depth->image), versionLabel(decl, a.image));
            }
            depth = &a;
            continue;
        }
        if (a.slot >= dx9::kMaxColorAttachments) {
            problems.add(
                "fragment pass \"{}\" renders {} to colour slot {}; the DX9 profile has "
                "slots 0 to {}",
                pass.name, versionLabel(decl, a.image), a.slot, dx9::kMaxColorAttachments - 1);
        }
        auto [it, inserted] = colors.emplace(a.slot, &a);
        if (!inserted) {
            problems.add("fragment pass \"{}\" renders {} and {} to the same colour slot {}",
                         pass.name, versionLabel(decl, it->second->image),
                         versionLabel(decl, a.image), a.slot);
        }
    }
    const size_t colorCount = pass.attachments.size() - (depth != nullptr ? 1 : 0);
    if (colorCount > dx9::kMaxColorAttachments) {
        problems.add(
            "fragment pass \"{}\" has {} colour attachments; the DX9 profile allows at "
            "most {} (split the pass)",
            pass.name, colorCount, dx9::kMaxColorAttachments);
    }
}

// A transfer pass copies and does nothing else: every use is in the transfer stage.
void checkTransferUses(const Declarations& decl, const PassNode& pass, Problems& problems) {
    if (!pass.attachments.empty()) {
        problems.add("transfer pass \"{}\" declares {} attachment(s); a transfer pass only copies",
                     pass.name, pass.attachments.size());
    }
    for (const Use& use : pass.uses) {
        if (use.handle.id >= decl.resources.size()) {
            continue;
        }
        const VkPipelineStageFlags2 other =
            use.access.stage & ~(VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT);
        if (other != 0 || use.access.stage == 0) {
            problems.add(
                "transfer pass \"{}\" uses {} in stage {}; a transfer pass only copies "
                "(stage TRANSFER or COPY)",
                pass.name, versionLabel(decl, use.handle), stageNames(use.access.stage));
        }
    }
}

}  // namespace

void checkPassRules(const Declarations& decl, Problems& problems) {
    for (const PassNode& pass : decl.passes) {
        if (pass.form == PassForm::Transfer) {
            checkTransferUses(decl, pass, problems);
            continue;
        }
        checkAttachments(decl, pass, problems);
        if (pass.form != PassForm::Fragment) {
            continue;
        }
        std::set<uint32_t> sizeChecked;
        for (const Use& use : pass.uses) {
            if (use.handle.id >= decl.resources.size()) {
                continue;
            }
            checkFragmentUse(decl, pass, use, problems);
            const ImageDesc& desc = decl.resources[use.handle.id].desc;
            if ((desc.width > dx9::kMaxImageSide || desc.height > dx9::kMaxImageSide) &&
                sizeChecked.insert(use.handle.id).second) {
                problems.add(
                    "fragment pass \"{}\" uses {} of size {}x{}; the DX9 profile allows "
                    "no side above {}",
                    pass.name, versionLabel(decl, use.handle), desc.width, desc.height,
                    dx9::kMaxImageSide);
            }
        }
    }
}

}  // namespace vs::fg::detail
