#pragma once
// What each frame of a run redid and cost, for the overlay and for `--timings FILE.json`:
// CPU ms (the frame's work, from its slot becoming free to its submission), GPU ms per pass
// (timestamps, known once the frame has completed), and which passes ran and why.

#include <cstdint>
#include <string>
#include <vector>

#include "viewer/host_renderer.hpp"
#include "vk/gpu_timer.hpp"

namespace vs::viewer {

struct FrameEntry {
    uint64_t frame = 0;
    uint32_t width = 0;
    uint32_t height = 0;
    double cpuMs = 0.0;       ///< the frame's CPU work
    double intervalMs = 0.0;  ///< since the previous frame started (1000 / fps)
    FrameReport report;
    std::vector<vk::PassTime> gpu;  ///< filled in when the frame has completed
    bool gpuKnown = false;
    double gpuMs() const;
};

class FrameLog {
public:
    /// Records a submitted frame; returns its index for complete().
    size_t add(FrameEntry entry);
    /// The GPU times of frame `index`, after it completed.
    void complete(size_t index, std::vector<vk::PassTime> gpu);
    const std::vector<FrameEntry>& entries() const { return entries_; }
    /// The latest frame whose GPU times are known, or null.
    const FrameEntry* latestComplete() const;

    /// The timings file: the device, the run's settings, and every frame.
    std::string json(const std::string& device, const std::string& scene) const;

private:
    std::vector<FrameEntry> entries_;
};

}  // namespace vs::viewer
