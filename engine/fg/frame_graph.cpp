#include "fg/frame_graph.hpp"

#include <algorithm>
#include <map>

#include "core/error.hpp"
#include "fg/detail/access.hpp"
#include "fg/detail/barriers.hpp"
#include "fg/detail/cull.hpp"
#include "fg/detail/dump.hpp"
#include "fg/detail/graph.hpp"
#include "fg/detail/order.hpp"
#include "fg/detail/transients.hpp"
#include "fg/detail/validate.hpp"

namespace vs::fg {

std::string_view toString(PassClock clock) {
    for (const auto& [name, value] : kPassClocks) {
        if (value == clock) {
            return name;
        }
    }
    return "unknown";
}

std::optional<PassClock> passClockNamed(std::string_view name) {
    for (const auto& [known, value] : kPassClocks) {
        if (known == name) {
            return value;
        }
    }
    return std::nullopt;
}

std::vector<std::string> passClockNames() {
    std::vector<std::string> names;
    for (const auto& [name, value] : kPassClocks) {
        names.emplace_back(name);
    }
    return names;
}

using detail::Declarations;
using detail::PassNode;
using detail::Plan;
using detail::Use;

ImageHandle PassBuilder::create(const std::string& name, const ImageDesc& desc) {
    Declarations& decl = graph_.impl_->decl;
    detail::ResourceNode resource;
    resource.name = name;
    resource.desc = desc;
    resource.creator = pass_;
    decl.resources.push_back(std::move(resource));
    return {static_cast<uint32_t>(decl.resources.size() - 1), 0};
}

void PassBuilder::read(ImageHandle handle, const Access& use) {
    graph_.impl_->decl.passes[pass_].uses.push_back({handle, use, false, use});
}

ImageHandle PassBuilder::write(ImageHandle handle, const Access& use, std::optional<Access> exit) {
    graph_.impl_->decl.passes[pass_].uses.push_back({handle, use, true, exit.value_or(use)});
    return handle.next();
}

ImageHandle PassBuilder::writeColor(ImageHandle handle, uint32_t slot, LoadOp load,
                                    VkClearColorValue clear, uint32_t level, uint32_t layer) {
    PassNode& pass = graph_.impl_->decl.passes[pass_];
    pass.uses.push_back({handle, access::kColorAttachment, true, access::kColorAttachment});
    Attachment attachment{handle, slot, load, {}, false, level, layer};
    attachment.clear.color = clear;
    pass.attachments.push_back(attachment);
    return handle.next();
}

ImageHandle PassBuilder::writeDepth(ImageHandle handle, LoadOp load, float clearDepth,
                                    uint32_t layer) {
    PassNode& pass = graph_.impl_->decl.passes[pass_];
    pass.uses.push_back({handle, access::kDepthAttachment, true, access::kDepthAttachment});
    Attachment attachment{handle, 0, load, {}, true, 0, layer};
    attachment.clear.depthStencil = {clearDepth, 0};
    pass.attachments.push_back(attachment);
    return handle.next();
}

void PassBuilder::sideEffect() {
    graph_.impl_->decl.passes[pass_].sideEffect = true;
}

FrameGraph::FrameGraph() : impl_(std::make_unique<Impl>()) {}
FrameGraph::~FrameGraph() = default;

ImageHandle FrameGraph::importImage(const std::string& name, const PhysicalImage& image,
                                    const Access& initial, const Access& final) {
    impl_->plan.reset();
    detail::ResourceNode resource;
    resource.name = name;
    resource.desc = image.desc;
    resource.imported = true;
    resource.physical = image;
    resource.initial = initial;
    resource.final = final;
    impl_->decl.resources.push_back(std::move(resource));
    return {static_cast<uint32_t>(impl_->decl.resources.size() - 1), 0};
}

void FrameGraph::addPass(const std::string& name, PassForm form,
                         const std::function<ExecuteFn(PassBuilder&)>& setup) {
    impl_->plan.reset();
    Declarations& decl = impl_->decl;
    const size_t passCount = decl.passes.size();
    const size_t resourceCount = decl.resources.size();
    decl.passes.push_back({name, form, {}, {}, false, {}});
    PassBuilder builder(*this, static_cast<uint32_t>(passCount));
    try {
        ExecuteFn execute = setup(builder);
        decl.passes[passCount].execute = std::move(execute);
    } catch (...) {
        // A setup that throws leaves no half-declared pass behind.
        decl.passes.resize(passCount);
        decl.resources.resize(resourceCount);
        throw;
    }
}

void FrameGraph::markOutput(ImageHandle handle) {
    impl_->plan.reset();
    impl_->decl.outputs.push_back(handle);
}

void FrameGraph::compile() {
    impl_->plan.reset();
    const Declarations& decl = impl_->decl;
    auto plan = std::make_unique<Plan>();
    plan->versions = detail::validate(decl);
    detail::cull(decl, *plan);
    detail::order(decl, *plan);
    detail::assignTransients(decl, *plan);
    detail::planBarriers(decl, *plan);
    impl_->plan = std::move(plan);
}

namespace {

const Plan& compiledPlan(const FrameGraph::Impl& impl, const char* call) {
    if (!impl.plan) {
        fail(
            "frame graph: {} needs a compiled graph; call compile() after the last addPass(), "
            "importImage() or markOutput()",
            call);
    }
    return *impl.plan;
}

class ExecuteContext final : public PassContext {
public:
    ExecuteContext(const Declarations& decl, const PassNode& pass, VkCommandBuffer cmd,
                   const std::function<const PhysicalImage*(uint32_t)>& physical)
        : decl_(decl), pass_(pass), cmd_(cmd), physical_(physical) {}

    VkCommandBuffer commandBuffer() const override { return cmd_; }

    const PhysicalImage& image(ImageHandle handle) const override {
        const bool declared = std::any_of(pass_.uses.begin(), pass_.uses.end(), [&](const Use& u) {
            return u.handle == handle || (u.write && u.handle.next() == handle);
        });
        if (!declared) {
            fail(
                "frame graph: pass \"{}\" asked for {} at execute time, but its setup did not "
                "declare that version; declare it with read() or write()",
                pass_.name, detail::versionLabel(decl_, handle));
        }
        return *physical_(handle.id);
    }

private:
    const Declarations& decl_;
    const PassNode& pass_;
    VkCommandBuffer cmd_;
    const std::function<const PhysicalImage*(uint32_t)>& physical_;
};

}  // namespace

namespace {

using PhysicalOf = std::function<const PhysicalImage*(uint32_t)>;

// One pass: its dynamic rendering (fragment passes with attachments) around its commands.
void runPass(const Declarations& decl, const PassNode& pass, Backend& backend,
             const PhysicalOf& physical) {
    backend.beginPass(pass.name, pass.form);
    const bool rendering = pass.form == PassForm::Fragment && !pass.attachments.empty();
    if (rendering) {
        // Colour attachments by slot, then depth: the order a backend lays them out in.
        std::vector<Attachment> attachments = pass.attachments;
        std::stable_sort(
            attachments.begin(), attachments.end(), [](const Attachment& a, const Attachment& b) {
                return std::make_pair(a.depth, a.slot) < std::make_pair(b.depth, b.slot);
            });
        std::vector<const PhysicalImage*> images;
        for (const Attachment& a : attachments) {
            images.push_back(physical(a.image.id));
        }
        backend.beginRendering(attachments, images);
    }
    if (pass.execute) {
        ExecuteContext context(decl, pass, backend.commandBuffer(), physical);
        pass.execute(context);
    }
    if (rendering) {
        backend.endRendering();
    }
    backend.endPass(pass.name);
}

}  // namespace

void FrameGraph::execute(Backend& backend) {
    const Plan& plan = compiledPlan(*impl_, "execute()");
    const Declarations& decl = impl_->decl;
    std::vector<PhysicalImage> slots;
    slots.reserve(plan.slots.size());
    for (uint32_t s = 0; s < plan.slots.size(); ++s) {
        slots.push_back(backend.transient(s, plan.slots[s].desc, plan.slots[s].usage));
    }
    const PhysicalOf physical = [&](uint32_t id) -> const PhysicalImage* {
        const detail::ResourceNode& r = decl.resources[id];
        return r.imported ? &r.physical : &slots[plan.slotOf[id]];
    };
    const auto runBarriers = [&](const std::vector<ImageBarrier>& barriers) {
        if (barriers.empty()) {
            return;
        }
        std::vector<const PhysicalImage*> images;
        for (const ImageBarrier& b : barriers) {
            images.push_back(physical(b.resource));
        }
        backend.barriers(barriers, images);
    };
    for (size_t position = 0; position < plan.order.size(); ++position) {
        runBarriers(plan.barriers[position]);
        runPass(decl, decl.passes[plan.order[position]], backend, physical);
    }
    runBarriers(plan.finalBarriers);
}

PlanDescription FrameGraph::describePlan() const {
    const Plan& plan = compiledPlan(*impl_, "describePlan()");
    const Declarations& decl = impl_->decl;
    PlanDescription out;
    std::map<uint32_t, uint32_t> indexOf;  // ImageHandle::id -> index in out.resources
    for (uint32_t p : plan.order) {
        const PassNode& pass = decl.passes[p];
        PlanDescription::Pass described{pass.name, pass.form, {}};
        for (const Use& use : pass.uses) {
            auto [it, added] = indexOf.try_emplace(use.handle.id, uint32_t(out.resources.size()));
            if (added) {
                const detail::ResourceNode& r = decl.resources[use.handle.id];
                out.resources.push_back({use.handle.id, r.name, r.desc, r.imported,
                                         r.imported ? r.physical : PhysicalImage{}, r.initial,
                                         r.final, 0});
            }
            out.resources[it->second].usage |= detail::usageOf(use.access);
            described.uses.push_back({it->second, use.access, use.write});
        }
        out.passes.push_back(std::move(described));
    }
    return out;
}

void FrameGraph::executePass(size_t position, Backend& backend,
                             std::span<const PhysicalImage> images) {
    const Plan& plan = compiledPlan(*impl_, "executePass()");
    if (position >= plan.order.size()) {
        fail("frame graph: executePass({}): the plan runs {} passes", position, plan.order.size());
    }
    const Declarations& decl = impl_->decl;
    // The description numbers resources in order of first use; rebuild that map.
    std::map<uint32_t, uint32_t> indexOf;
    for (uint32_t p : plan.order) {
        for (const Use& use : decl.passes[p].uses) {
            indexOf.try_emplace(use.handle.id, uint32_t(indexOf.size()));
        }
    }
    if (images.size() != indexOf.size()) {
        fail("frame graph: executePass({}): {} images bound, the plan uses {}", position,
             images.size(), indexOf.size());
    }
    const PhysicalOf physical = [&](uint32_t id) -> const PhysicalImage* {
        return &images[indexOf.at(id)];
    };
    runPass(decl, decl.passes[plan.order[position]], backend, physical);
}

void FrameGraph::rebindImport(ImageHandle image, const PhysicalImage& physical) {
    if (image.id >= impl_->decl.resources.size() || !impl_->decl.resources[image.id].imported) {
        fail("frame graph: rebindImport: {} is not an imported image",
             detail::imageLabel(impl_->decl, image.id));
    }
    detail::ResourceNode& r = impl_->decl.resources[image.id];
    if (!(physical.desc == r.desc)) {
        fail("frame graph: rebindImport: \"{}\" was imported as {}x{}, rebound as {}x{}", r.name,
             r.desc.width, r.desc.height, physical.desc.width, physical.desc.height);
    }
    r.physical = physical;
}

std::string FrameGraph::dumpText() const {
    return detail::dumpText(impl_->decl, impl_->plan.get());
}

std::string FrameGraph::dumpDot() const {
    return detail::dumpDot(impl_->decl, impl_->plan.get());
}

std::vector<std::string> FrameGraph::orderedPasses() const {
    const Plan& plan = compiledPlan(*impl_, "orderedPasses()");
    std::vector<std::string> names;
    for (uint32_t p : plan.order) {
        names.push_back(impl_->decl.passes[p].name);
    }
    return names;
}

std::vector<std::string> FrameGraph::culledPasses() const {
    const Plan& plan = compiledPlan(*impl_, "culledPasses()");
    std::vector<std::string> names;
    for (const detail::CulledPass& c : plan.culled) {
        names.push_back(impl_->decl.passes[c.pass].name);
    }
    return names;
}

bool FrameGraph::isCompiled() const {
    return impl_->plan != nullptr;
}

const std::vector<ImageBarrier>& FrameGraph::barriersBefore(const std::string& pass) const {
    const Plan& plan = compiledPlan(*impl_, "barriersBefore()");
    for (size_t position = 0; position < plan.order.size(); ++position) {
        if (impl_->decl.passes[plan.order[position]].name == pass) {
            return plan.barriers[position];
        }
    }
    fail("frame graph: barriersBefore(\"{}\"): no running pass has that name", pass);
}

const std::vector<ImageBarrier>& FrameGraph::finalBarriers() const {
    return compiledPlan(*impl_, "finalBarriers()").finalBarriers;
}

std::string FrameGraph::cullReason(const std::string& pass) const {
    const Plan& plan = compiledPlan(*impl_, "cullReason()");
    for (const detail::CulledPass& c : plan.culled) {
        if (impl_->decl.passes[c.pass].name == pass) {
            return c.reason;
        }
    }
    return {};
}

std::optional<uint32_t> FrameGraph::transientSlot(ImageHandle image) const {
    const Plan& plan = compiledPlan(*impl_, "transientSlot()");
    if (image.id >= plan.slotOf.size() || plan.slotOf[image.id] == detail::kNoSlot) {
        return std::nullopt;
    }
    return plan.slotOf[image.id];
}

const std::string& FrameGraph::imageName(uint32_t id) const {
    if (id >= impl_->decl.resources.size()) {
        fail("frame graph: imageName({}): {}", id, detail::imageLabel(impl_->decl, id));
    }
    return impl_->decl.resources[id].name;
}

}  // namespace vs::fg
