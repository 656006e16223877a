// `volshadow render --script FILE --frames-out DIR`: the viewer's frames without a window.
// The same host renderer and frame slots as `view`; the picture goes to an offscreen RGBA8
// image per slot instead of a swapchain image, and there is no overlay.

#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "core/error.hpp"
#include "fg/vulkan_backend.hpp"
#include "viewer/frame_run.hpp"
#include "viewer/frame_slots.hpp"
#include "viewer/host_renderer.hpp"
#include "viewer/run_options.hpp"
#include "vk/context.hpp"

namespace vs::viewer {

namespace {
using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}
}  // namespace

int runHeadless(const RunOptions& o) {
    if (!o.script) {
        fail("render --frames-out and --script go together: give --script FILE");
    }
    vk::Context context(o.context);
    HostRenderer renderer(context, o.scene, kFramesInFlight);
    FrameSlots slots(context, kFramesInFlight);
    FrameRun run(renderer, o.framesOut, o.saveDir);
    fg::TransientPool pictures(context);
    const std::string device = context.properties().deviceName;
    const Clock::time_point begun = Clock::now();
    Clock::time_point previousStart = begun;
    for (uint32_t frame = 0; frame < o.script->frames(); ++frame) {
        const ScriptFrame scripted = o.script->at(frame);
        ViewState state = scriptedState(scripted, o.start, o.scene);
        state.overlay = false;
        const uint32_t width = scripted.width.value_or(o.width);
        const uint32_t height = scripted.height.value_or(o.height);

        const uint32_t slot = frame % kFramesInFlight;
        slots.wait(slot);
        run.completed(slot);
        const Clock::time_point start = Clock::now();
        const vk::Image& picture = pictures.get(
            slot, {.width = width, .height = height, .format = VK_FORMAT_R8G8B8A8_UNORM},
            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        const FrameTarget target{picture.physical(), fg::access::kNone, fg::access::kNone};
        FrameExtras extras;
        extras.readBack = run.readsBack(false);
        FrameEntry entry;
        entry.report = renderer.record(slots.begin(slot), slot, state, target, extras);
        slots.submit(slot, VK_NULL_HANDLE, VK_NULL_HANDLE);
        entry.frame = frame;
        entry.width = width;
        entry.height = height;
        entry.cpuMs = msBetween(start, Clock::now());
        entry.intervalMs = frame == 0 ? 0.0 : msBetween(previousStart, start);
        previousStart = start;
        run.submitted(slot, std::move(entry), false);
    }
    for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) {
        slots.wait(slot);
        run.completed(slot);
    }
    fmt::print(stderr, "volshadow: {} frames in {:.1f} s on {}{}\n", o.script->frames(),
               msBetween(begun, Clock::now()) * 1e-3, device,
               o.framesOut.empty() ? "" : fmt::format(", written to {}", o.framesOut));
    if (!o.timings.empty()) {
        run.writeTimings(o.timings, device, o.scene.source);
    }
    if (context.validationEnabled() && context.validationLog().count() > 0) {
        fail("render: {} validation message(s) (see above)", context.validationLog().count());
    }
    return 0;
}

}  // namespace vs::viewer
