#pragma once
// The bookkeeping of a run of frames, windowed or not: each submitted frame's entry in the
// log, and, once its slot's fence has signalled, its GPU times and the files of a frame that
// was read back (--frames-out, or a saved frame).

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "viewer/frame_log.hpp"
#include "viewer/frame_slots.hpp"
#include "viewer/host_renderer.hpp"

namespace vs::viewer {

class FrameRun {
public:
    FrameRun(HostRenderer& renderer, std::string framesOut, std::string saveDir);

    /// Whether frame `frame` is read back: every frame with --frames-out, or a saved one.
    bool readsBack(bool save) const { return !framesOut_.empty() || save; }
    /// Records that slot `slot` was submitted with frame `entry`; `save` writes it to the
    /// save folder too.
    void submitted(uint32_t slot, FrameEntry entry, bool save);
    /// After slot `slot`'s fence: its frame's GPU times, and its files.
    void completed(uint32_t slot);

    const FrameLog& log() const { return log_; }
    const std::string& lastSaved() const { return lastSaved_; }
    /// Writes the timings file (atomically).
    void writeTimings(const std::string& path, const std::string& device,
                      const std::string& scene) const;

private:
    struct Pending {
        size_t entry = 0;
        uint64_t frame = 0;
        bool readBack = false;
        bool save = false;
    };
    HostRenderer& renderer_;
    std::string framesOut_;
    std::string saveDir_;
    FrameLog log_;
    std::array<std::optional<Pending>, kFramesInFlight> pending_;
    std::string lastSaved_;
    uint64_t saved_ = 0;
};

}  // namespace vs::viewer
