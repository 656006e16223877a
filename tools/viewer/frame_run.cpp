#include "viewer/frame_run.hpp"

#include <fmt/format.h>

#include "core/atomic_write.hpp"
#include "viewer/frame_files.hpp"

namespace vs::viewer {

FrameRun::FrameRun(HostRenderer& renderer, std::string framesOut, std::string saveDir)
    : renderer_(renderer), framesOut_(std::move(framesOut)), saveDir_(std::move(saveDir)) {
    if (!framesOut_.empty()) {
        prepareFramesDir(framesOut_, "--frames-out");
    }
}

void FrameRun::submitted(uint32_t slot, FrameEntry entry, bool save) {
    const uint64_t frame = entry.frame;
    const size_t index = log_.add(std::move(entry));
    pending_.at(slot) = Pending{index, frame, readsBack(save), save};
}

void FrameRun::completed(uint32_t slot) {
    std::optional<Pending>& p = pending_.at(slot);
    if (!p) {
        return;
    }
    log_.complete(p->entry, renderer_.passTimes(slot));
    if (p->readBack) {
        const FramePixels pixels = renderer_.pixels(slot);
        if (!framesOut_.empty()) {
            writeFrameFiles(frameStem(framesOut_, p->frame), pixels);
        }
        if (p->save) {
            prepareFramesDir(saveDir_, "--save-dir");
            const std::filesystem::path stem =
                std::filesystem::path(saveDir_) / fmt::format("volshadow_{:04d}", saved_++);
            writeFrameFiles(stem, pixels);
            lastSaved_ = stem.string() + ".exr/.png";
            fmt::print(stderr, "volshadow: saved frame {} as {}\n", p->frame, lastSaved_);
        }
    }
    p.reset();
}

void FrameRun::writeTimings(const std::string& path, const std::string& device,
                            const std::string& scene) const {
    writeTextFileAtomically(path, log_.json(device, scene));
}

}  // namespace vs::viewer
