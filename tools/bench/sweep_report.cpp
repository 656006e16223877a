#include "sweep_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace vs::bench {

namespace {

/// The settings a point's method reads; the others are left empty (CSV) or out (JSON). The
/// columns are those the scene's light gets (minmax::columnsFor).
nlohmann::json settingsJson(const SweepPoint& p, const std::string& light) {
    const render::RenderSettings& s = p.settings;
    const minmax::MinmaxSettings& m = s.minmax;
    nlohmann::json json{{"shadow_size", s.shadowSize}, {"steps", s.steps}};
    if (p.method == render::Method::Raymarch) {
        json["path"] = s.path == fg::PassForm::Compute ? "compute" : "fragment";
        return json;
    }
    // Min-max has fragment passes only (a compute form would be recorded here); incremental
    // integration runs on the CPU.
    json["path"] = p.method == render::Method::Minmax ? "fragment" : "cpu";
    json["slices"] = m.slices;
    json["columns"] = minmax::columnsFor(m, light == "directional");
    json["terms"] = m.terms;
    json["svd_grid"] = m.gridBeta;  // 0: chosen from the phase function's |g|
    json["epipole_angle"] = m.epipoleAngle;
    if (p.method == render::Method::Minmax) {
        json["sample_spacing"] = m.sampleSpacing;  // 0: a walk per pixel; the GPU passes only
    }
    return json;
}

constexpr const char* kColumns[] = {
    "scene",          "light",          "method",      "knobs",    "path",       "shadow_size",
    "steps",          "slices",         "columns",     "terms",    "svd_grid",   "epipole_angle",
    "sample_spacing", "error_same_map", "error_exact", "frame_ms", "scatter_ms", "cpu_ms",
    "svd_terms_used", "marched_pixels", "bound_hits",  "seconds"};

std::string cell(const nlohmann::json& settings, const char* key) {
    if (!settings.contains(key)) {
        return "";
    }
    const nlohmann::json& v = settings[key];
    return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace

std::string sweepCsv(const SweepResult& result) {
    std::string out;
    for (const char* column : kColumns) {
        out += (out.empty() ? "" : ",") + std::string(column);
    }
    out += "\n";
    for (const SweepRow& r : result.rows) {
        const nlohmann::json s = settingsJson(r.point, result.light);
        const bool minmax = r.point.method == render::Method::Minmax;
        out += fmt::format(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{:.6g},{:.6g},{:.4f},{:.4f},{:.4f},{},{},{},"
            "{:.2f}\n",
            result.name, result.light, render::toString(r.point.method), r.point.knobs,
            cell(s, "path"), cell(s, "shadow_size"), cell(s, "steps"), cell(s, "slices"),
            cell(s, "columns"), cell(s, "terms"), cell(s, "svd_grid"), cell(s, "epipole_angle"),
            cell(s, "sample_spacing"), r.errorSameMap, r.errorExact, r.frameMs, r.scatterMs,
            r.cpuMs,
            r.point.method == render::Method::Raymarch ? std::string()
                                                       : fmt::format("{}", r.svdTerms),
            minmax ? fmt::format("{}", r.minmax.marchedPixels) : std::string(),
            minmax ? fmt::format("{}", r.minmax.boundHits) : std::string(), r.seconds);
    }
    return out;
}

std::string sweepJson(const SweepRunInfo& info, const SweepResult& result) {
    const SweepConfig& c = info.config;
    nlohmann::json points = nlohmann::json::array();
    for (const SweepRow& r : result.rows) {
        nlohmann::json passes = nlohmann::json::object();
        for (const vk::PassTime& pass : r.gpu.passes) {
            passes[pass.name] = pass.ms;
        }
        nlohmann::json point{{"method", render::toString(r.point.method)},
                             {"knobs", r.point.knobs},
                             {"settings", settingsJson(r.point, result.light)},
                             {"error_same_map", r.errorSameMap},
                             {"error_exact", r.errorExact},
                             {"frame_ms", r.frameMs},
                             {"scatter_ms", r.scatterMs},
                             {"gpu_passes_ms", passes},
                             {"seconds", r.seconds}};
        if (r.point.method == render::Method::Incremental) {
            point["cpu_ms"] = r.cpuMs;
        }
        if (r.point.method != render::Method::Raymarch) {
            point["svd_terms_used"] = r.svdTerms;
        }
        if (r.point.method == render::Method::Minmax) {
            point["marched_pixels"] = r.minmax.marchedPixels;
            point["bound_hits"] = r.minmax.boundHits;
            point["pixels"] = r.minmax.pixels;
        }
        points.push_back(std::move(point));
    }
    nlohmann::json refused = nlohmann::json::array();
    for (const auto& [point, message] : result.refused) {
        refused.push_back({{"method", render::toString(point.method)},
                           {"knobs", point.knobs},
                           {"settings", settingsJson(point, result.light)},
                           {"message", message}});
    }
    nlohmann::json references = nlohmann::json::object();
    for (const auto& [size, seconds] : result.referenceSeconds) {
        references[fmt::format("{}", size)] = seconds;
    }
    const nlohmann::json json{
        {"scene", result.name},
        {"light", result.light},
        {"notes", result.notes},
        {"has_svd_tables", result.traits.hasSvdTables},
        {"has_shadow_map", result.traits.hasShadowMap},
        {"device", info.run.device},
        {"command", info.run.command},
        {"load_average_start", info.run.loadAtStart},
        {"load_average_end", info.run.loadAtEnd},
        {"cpus", info.run.cpus},
        {"error_metric",
         "relative L1 of the scatter AOV against the CPU reference: error_same_map on the "
         "point's own shadow map and surface distances, error_exact with exact ray-triangle "
         "visibility and ray ends"},
        {"time_metric",
         "GPU ms per pass at the timing size, final AOV, median of the timed frames after a "
         "warm-up frame; scatter_ms the volumetric passes; incremental: scatter_ms its CPU "
         "wall ms (setup included, readback excluded), frame_ms that plus its GPU passes"},
        {"error_size", {c.errorSize.width, c.errorSize.height}},
        {"timing_size", {c.timingSize.width, c.timingSize.height}},
        {"frames", c.frames},
        {"cpu_threads", c.cpuThreads},
        {"knob_lists", info.knobs},
        {"reference_seconds_by_shadow_size", references},
        {"exact_reference_seconds", result.exactReferenceSeconds},
        {"scene_seconds", result.seconds},
        {"points", points},
        {"refused", refused}};
    return json.dump(1) + "\n";
}

}  // namespace vs::bench
