#include "viewer/plan_passes.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace vs::viewer {

namespace {

using volshadow::ResourceRole;

constexpr uint32_t kFirstPoolSlot = 0;

fg::ImageDesc descOf(const volshadow::ResourceDescription& r) {
    return {.width = r.width,
            .height = r.height,
            .format = r.format,
            .mipLevels = r.mipLevels,
            .layers = r.layers,
            .cube = r.cube};
}

const char* roleName(ResourceRole role) {
    switch (role) {
        case ResourceRole::Input:
            return "input";
        case ResourceRole::Output:
            return "output";
        case ResourceRole::Intermediate:
            return "intermediate";
        case ResourceRole::Persistent:
            return "persistent";
    }
    return "?";
}

}  // namespace

std::string planShape(const volshadow::FramePlan& plan) {
    std::string shape;
    for (const volshadow::ResourceDescription& r : plan.resources) {
        shape += fmt::format("{} {} {} {}x{}x{}x{} {} {}:{}:{} {}:{}:{};", r.name, roleName(r.role),
                             int(r.format), r.width, r.height, r.layers, r.mipLevels, r.usage,
                             r.initial.stage, r.initial.access, int(r.initial.layout),
                             r.final.stage, r.final.access, int(r.final.layout));
    }
    for (const volshadow::PassDescription& p : plan.passes) {
        shape += fmt::format("|{} {}", p.name, int(p.form));
        for (const volshadow::ResourceUse& u : p.uses) {
            shape += fmt::format(" {}:{}:{}:{}:{}", u.resource, u.stage, u.access, int(u.layout),
                                 u.write);
        }
    }
    return shape;
}

void bindPlan(PlanFrame& frame, const std::map<std::string, fg::PhysicalImage>& hostImages) {
    const volshadow::FramePlan& plan = frame.plan;
    frame.bindings.assign(plan.resources.size(), {});
    for (size_t i = 0; i < plan.resources.size(); ++i) {
        const volshadow::ResourceDescription& r = plan.resources[i];
        volshadow::ImageBinding& b = frame.bindings[i];
        if (r.role == ResourceRole::Persistent) {
            b.image = r.image;
            continue;
        }
        if (r.role == ResourceRole::Intermediate) {
            const vk::Image& image =
                frame.intermediates.get(kFirstPoolSlot + uint32_t(i), descOf(r), r.usage);
            b = {image.handle(), image.view(), image.physical().subresourceViews};
            continue;
        }
        const auto host = hostImages.find(r.name);
        if (host == hostImages.end()) {
            fail(
                "viewer: volshadow's plan names the host image \"{}\", which the viewer does "
                "not have",
                r.name);
        }
        b = {host->second.image, host->second.view, host->second.subresourceViews};
    }
}

void addPlanPasses(fg::FrameGraph& graph, PlanFrame& frame,
                   std::map<std::string, fg::ImageHandle>& hostHandles) {
    const volshadow::FramePlan& plan = frame.plan;
    std::vector<fg::ImageHandle> handles(plan.resources.size());
    frame.persistentImports.assign(plan.resources.size(), {});
    for (size_t i = 0; i < plan.resources.size(); ++i) {
        const volshadow::ResourceDescription& r = plan.resources[i];
        if (r.role == ResourceRole::Input || r.role == ResourceRole::Output) {
            const auto host = hostHandles.find(r.name);
            if (host == hostHandles.end()) {
                fail(
                    "viewer: volshadow's plan names the host image \"{}\", which the viewer's "
                    "graph does not have",
                    r.name);
            }
            handles[i] = host->second;
            continue;
        }
        // volshadow's own images: an intermediate's content is discarded on entry; a
        // persistent one (a slot's tables, its copy of the shadow map) starts and ends as the
        // plan says.
        const volshadow::ImageBinding& b = frame.bindings[i];
        const fg::PhysicalImage physical{b.image, b.view, descOf(r), b.subresourceViews};
        const bool persistent = r.role == ResourceRole::Persistent;
        const fg::Access initial =
            persistent ? fg::Access{r.initial.stage, r.initial.access, r.initial.layout, "kept"}
                       : fg::access::kNone;
        const fg::Access final =
            persistent ? fg::Access{r.final.stage, r.final.access, r.final.layout, "kept"}
                       : fg::access::kNone;
        handles[i] =
            graph.importImage(fmt::format("volshadow {}", r.name), physical, initial, final);
        if (persistent) {
            frame.persistentImports[i] = handles[i];
        }
    }
    for (size_t p = 0; p < plan.passes.size(); ++p) {
        const volshadow::PassDescription& pass = plan.passes[p];
        graph.addPass(pass.name, pass.form, [&](fg::PassBuilder& builder) -> fg::ExecuteFn {
            for (const volshadow::ResourceUse& use : pass.uses) {
                const fg::Access access{use.stage, use.access, use.layout, "volshadow"};
                if (use.write) {
                    handles[use.resource] = builder.write(handles[use.resource], access);
                } else {
                    builder.read(handles[use.resource], access);
                }
            }
            // volshadow's passes draw into images the host's graph knows nothing else about
            // (its persistent tables): keep each pass even where no later pass reads them.
            builder.sideEffect();
            PlanFrame* target = &frame;
            return [target, p](fg::PassContext& ctx) {
                target->plan.passes.at(p).record(ctx.commandBuffer(), target->bindings);
            };
        });
    }
    for (size_t i = 0; i < plan.resources.size(); ++i) {
        const volshadow::ResourceDescription& r = plan.resources[i];
        if (r.role == ResourceRole::Input || r.role == ResourceRole::Output) {
            hostHandles[r.name] = handles[i];
        }
    }
}

void rebindPersistent(fg::FrameGraph& graph, const PlanFrame& frame) {
    for (size_t i = 0; i < frame.persistentImports.size(); ++i) {
        if (frame.persistentImports[i].valid()) {
            const volshadow::ImageBinding& b = frame.bindings[i];
            graph.rebindImport(frame.persistentImports[i],
                               {b.image, b.view, descOf(frame.plan.resources[i]), {}});
        }
    }
}

}  // namespace vs::viewer
