#include "viewer/frame_log.hpp"

#include <nlohmann/json.hpp>

namespace vs::viewer {

double FrameEntry::gpuMs() const {
    double total = 0.0;
    for (const vk::PassTime& pass : gpu) {
        total += pass.ms;
    }
    return total;
}

size_t FrameLog::add(FrameEntry entry) {
    entries_.push_back(std::move(entry));
    return entries_.size() - 1;
}

void FrameLog::complete(size_t index, std::vector<vk::PassTime> gpu) {
    FrameEntry& e = entries_.at(index);
    e.gpu = std::move(gpu);
    e.gpuKnown = true;
}

const FrameEntry* FrameLog::latestComplete() const {
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
        if (it->gpuKnown) {
            return &*it;
        }
    }
    return nullptr;
}

std::string FrameLog::json(const std::string& device, const std::string& scene) const {
    nlohmann::json frames = nlohmann::json::array();
    for (const FrameEntry& e : entries_) {
        nlohmann::json passes = nlohmann::json::array();
        for (const vk::PassTime& p : e.gpu) {
            passes.push_back({{"name", p.name}, {"gpu_ms", p.ms}});
        }
        const FrameReport& r = e.report;
        frames.push_back({{"frame", e.frame},
                          {"width", e.width},
                          {"height", e.height},
                          {"cpu_ms", e.cpuMs},
                          {"interval_ms", e.intervalMs},
                          {"volumetrics_update_ms", r.updateMs},
                          {"graph_ms", r.graphMs},
                          {"gpu_ms", e.gpuMs()},
                          {"changed", r.changes.names()},
                          {"passes_run", r.passes},
                          {"passes", passes},
                          {"shadow_map_rendered", r.shadowRendered},
                          {"shadow_map_resampled", r.shadowResampled},
                          {"tables_recomputed", r.tablesRecomputed},
                          {"tables_uploaded", r.tablesUploaded},
                          {"graph_rebuilt", r.graphRebuilt},
                          {"svd_terms", r.svdTerms},
                          {"svd_residual", r.svdResidual}});
    }
    const nlohmann::json root{{"device", device}, {"scene", scene}, {"frames", frames}};
    return root.dump(1) + "\n";
}

}  // namespace vs::viewer
