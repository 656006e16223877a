// `volshadow view`: the window's frame loop. Each frame: events, the script's or the user's
// changes, the slot's fence (then that slot's last frame's GPU times and files), an acquired
// swapchain image, the overlay's UI, the frame recorded by the host renderer, submission and
// presentation. Two frames are in flight; a resize or an out-of-date swapchain rebuilds it.

#include <chrono>
#include <memory>

#include <fmt/format.h>

#include "core/error.hpp"
#include "viewer/camera_control.hpp"
#include "viewer/frame_run.hpp"
#include "viewer/frame_slots.hpp"
#include "viewer/host_renderer.hpp"
#include "viewer/input.hpp"
#include "viewer/overlay.hpp"
#include "viewer/panel.hpp"
#include "viewer/run_options.hpp"
#include "viewer/swapchain.hpp"
#include "viewer/window.hpp"
#include "vk/context.hpp"

namespace vs::viewer {

namespace {

using Clock = std::chrono::steady_clock;

double msBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

// An acquired image is written first by the display pass: its layout transition must wait
// for the acquire semaphore, which the submission waits on at this stage.
const fg::Access kAcquired{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_NONE,
                           VK_IMAGE_LAYOUT_UNDEFINED, "acquired"};
const fg::Access kPresented{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                            VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, "present"};

class Surface {
public:
    Surface(vk::Context& context, const Window& window)
        : instance_(context.instance()), surface_(window.createSurface(context.instance())) {}
    ~Surface() { vkDestroySurfaceKHR(instance_, surface_, nullptr); }
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkSurfaceKHR handle() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_;
};

bool sameSize(VkExtent2D a, VkExtent2D b) {
    return a.width == b.width && a.height == b.height;
}

}  // namespace

int runWindowed(const RunOptions& o) {
    Window window(o.width, o.height, fmt::format("volshadow view {}", o.scene.source));
    vk::ContextOptions contextOptions = o.context;
    contextOptions.instanceExtensions = window.instanceExtensions();
    contextOptions.deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    vk::Context context(contextOptions);
    const Surface surface(context, window);
    Swapchain swapchain(context, surface.handle(), o.presentMode, window.framebufferSize());
    HostRenderer renderer(context, o.scene, kFramesInFlight);
    Overlay overlay(context, window, swapchain, kFramesInFlight);
    FrameSlots slots(context, kFramesInFlight);
    FrameRun run(renderer, o.framesOut, o.saveDir);
    CameraControl camera(o.start.camera, o.scene.bounds);
    camera.place(o.start.camera);
    Input input;
    const scene::Medium startMedium = o.start.medium.value_or(defaultFog(o.scene));
    const std::string device = context.properties().deviceName;
    fmt::print(stderr, "volshadow: view on {}, {} presentation, {} frames in flight\n", device,
               presentModeName(o.presentMode), kFramesInFlight);

    ViewState state = o.start;
    std::string refusal;
    bool rebuild = false;
    Clock::time_point previousStart = Clock::now();
    for (uint64_t frame = 0;; ++frame) {
        window.pollEvents();
        if (window.shouldClose() || (o.script && frame >= o.script->frames())) {
            break;
        }
        if (!window.waitWhileMinimised()) {
            break;
        }
        ViewState next = state;
        bool save = false;
        if (o.script) {
            const ScriptFrame scripted = o.script->at(uint32_t(frame));
            next = scriptedState(scripted, o.start, o.scene);
            if (scripted.width && scripted.height &&
                !sameSize(window.framebufferSize(), {*scripted.width, *scripted.height})) {
                window.resizeTo(*scripted.width, *scripted.height);
            }
        }

        const uint32_t slot = uint32_t(frame % kFramesInFlight);
        slots.wait(slot);
        run.completed(slot);
        const Clock::time_point start = Clock::now();
        const double intervalMs = frame == 0 ? 0.0 : msBetween(previousStart, start);
        previousStart = start;

        if (rebuild || !sameSize(window.framebufferSize(), swapchain.extent())) {
            swapchain.recreate(window.framebufferSize());
            overlay.swapchainChanged(swapchain);
            rebuild = false;
        }
        const std::optional<uint32_t> image = swapchain.acquire(slots.acquired(slot));
        if (!image) {
            rebuild = true;
            --frame;  // the same frame again, on a new swapchain
            continue;
        }

        overlay.begin();
        if (!o.script) {
            const InputActions keys =
                input.apply(window, overlay.wantsMouse(), overlay.wantsKeyboard(),
                            intervalMs * 1e-3, camera, next);
            save = keys.saveFrame;
            if (keys.quit) {
                window.requestClose();
            }
        }
        if (next.overlay) {
            const PanelActions clicked =
                drawPanel(next, camera, startMedium, run.log(), device, refusal, run.lastSaved());
            save = save || clicked.saveFrame;
            if (clicked.quit) {
                window.requestClose();
            }
        }
        overlay.end();

        const FrameTarget target{swapchain.image(*image), kAcquired, kPresented};
        FrameReport report;
        const auto record = [&](const ViewState& s) {
            FrameExtras extras;
            if (s.overlay) {
                extras.overlay = [&overlay](VkCommandBuffer cmd, const fg::PhysicalImage& img) {
                    overlay.draw(cmd, img);
                };
            }
            extras.readBack = run.readsBack(save);
            return renderer.record(slots.begin(slot), slot, s, target, extras);
        };
        try {
            report = record(next);
            if (changesBetween(state, next).any()) {
                refusal.clear();
            }
            state = next;
        } catch (const vs::Error& e) {
            if (o.script) {
                throw;
            }
            // A setting volshadow refuses: say so on the panel and keep the last good one.
            refusal = e.what();
            report = record(state);
            camera.place(state.camera);
        }
        slots.submit(slot, slots.acquired(slot), swapchain.renderedSemaphore(*image));
        FrameEntry entry;
        entry.frame = frame;
        entry.width = target.image.desc.width;
        entry.height = target.image.desc.height;
        entry.cpuMs = msBetween(start, Clock::now());
        entry.intervalMs = intervalMs;
        entry.report = std::move(report);
        run.submitted(slot, std::move(entry), save);
        if (!swapchain.present(*image)) {
            rebuild = true;
        }
    }
    for (uint32_t slot = 0; slot < kFramesInFlight; ++slot) {
        slots.wait(slot);
        run.completed(slot);
    }
    if (!o.timings.empty()) {
        run.writeTimings(o.timings, device, o.scene.source);
    }
    if (context.validationEnabled() && context.validationLog().count() > 0) {
        fail("view: {} validation message(s) (see above)", context.validationLog().count());
    }
    return 0;
}

}  // namespace vs::viewer
