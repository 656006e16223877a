// volshadow-walk-stats: where the min-max walk's time goes, per pixel (issue 12, "find where
// the time goes"). For each scene it runs the CPU twin of the GPU passes (engine/minmax, in
// float as the shaders) on a shadow map and surface distances traced on the CPU, and counts
// per traversed pixel: the tree texels the walk reads (one an iteration of the shader's loop;
// a texel holds a node's two children, so an iteration visits one or two nodes), the nodes it
// visits, the lit runs it finds (two edges each; the shader's walk reads its tables once per
// round of seven or eight edges), and what a SIMD group of eight lanes pays: every lane of a
// group runs as many loop iterations as its longest walk, so the group's cost is eight times
// its maximum. Groups are eight pixels in a row (a compute form's 8x8 workgroup, lane by lane)
// and 4x2 blocks (the fragment rasteriser's). And the nodes taken from the texel read for
// their left sibling: the reads a texel of one node would have taken besides. A program to
// run by hand (docs/results.md, "Where the walk's time goes"), not a test.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "minmax/minmax_emulator.hpp"
#include "reference/camera_rays.hpp"
#include "reference/cpu_shadow_map.hpp"
#include "reference/surface_distance.hpp"
#include "reference/triangle_bvh.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/light_projection.hpp"

namespace {

using namespace vs;

struct Options {
    std::vector<std::string> scenes{"colonnade", "window_room", "projector", "canopy"};
    std::string scenesDir = VOLSHADOW_SCENES_DIR;
    std::string size = "256x256";
    uint32_t shadowSize = 1024;
    minmax::MinmaxSettings minmax;
};

// Per pixel: texel reads (0 for a pixel that is marched instead), nodes, lit runs, rounds.
struct PixelWalks {
    uint32_t width = 0, height = 0;
    std::vector<uint32_t> reads, nodes, runs, paired, rounds, oddRounds;
    std::vector<bool> traversed;
    size_t marched = 0;
};

PixelWalks walkEveryPixel(const scene::Scene& scene, uint32_t width, uint32_t height,
                          const reference::SurfaceDistance& surfaces,
                          const minmax::ShadowMapView& map, const minmax::MinmaxSettings& s) {
    const minmax::MinmaxFrame frame = minmax::prepareMinmaxFrame(scene, width, height, map, s);
    PixelWalks w;
    w.width = width;
    w.height = height;
    w.reads.assign(size_t{width} * height, 0);
    w.nodes.assign(w.reads.size(), 0);
    w.runs.assign(w.reads.size(), 0);
    w.paired.assign(w.reads.size(), 0);
    w.rounds.assign(w.reads.size(), 0);
    w.oddRounds.assign(w.reads.size(), 0);
    w.traversed.assign(w.reads.size(), false);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const glm::dvec3 v = reference::cameraRayDirection(scene.camera, width, height, x, y);
            const double far = reference::farPlaneDistance(scene.camera, v);
            const std::optional<double> hit = surfaces(x, y, scene.camera.position, v);
            const glm::vec3 vf(v);
            if (minmax::rayMarched(frame, s, vf, float(far))) {
                ++w.marched;
                continue;
            }
            minmax::TraversalResult walk;
            (void)minmax::minmaxPixel(scene, frame, s, vf, float(hit ? *hit : far), &walk);
            const size_t i = size_t{y} * width + x;
            w.reads[i] = walk.reads;
            w.nodes[i] = walk.iterations;
            w.runs[i] = walk.runs;
            w.paired[i] = walk.pairedNodes;
            w.rounds[i] = walk.edgeRounds;
            w.oddRounds[i] = walk.oddRounds;
            w.traversed[i] = true;
        }
    }
    return w;
}

// Mean over groups of gw x gh pixels of the largest read count in the group, per lane: what
// each lane pays when the group runs as long as its longest walk.
double paidPerLane(const PixelWalks& w, uint32_t gw, uint32_t gh) {
    double sum = 0.0;
    size_t lanes = 0;
    for (uint32_t y0 = 0; y0 + gh <= w.height; y0 += gh) {
        for (uint32_t x0 = 0; x0 + gw <= w.width; x0 += gw) {
            uint32_t most = 0, traversed = 0;
            for (uint32_t y = y0; y < y0 + gh; ++y) {
                for (uint32_t x = x0; x < x0 + gw; ++x) {
                    const size_t i = size_t{y} * w.width + x;
                    most = std::max(most, w.reads[i]);
                    traversed += w.traversed[i] ? 1 : 0;
                }
            }
            sum += double(most) * traversed;
            lanes += traversed;
        }
    }
    return lanes > 0 ? sum / double(lanes) : 0.0;
}

std::string row(const std::string& name, const PixelWalks& w, double traceSeconds) {
    size_t traversed = 0;
    double reads = 0.0, nodes = 0.0, edges = 0.0, rounds = 0.0, paired = 0.0, odd = 0.0;
    std::vector<uint32_t> sorted;
    for (size_t i = 0; i < w.reads.size(); ++i) {
        if (!w.traversed[i]) {
            continue;
        }
        ++traversed;
        reads += w.reads[i];
        nodes += w.nodes[i];
        paired += w.paired[i];
        edges += 2.0 * w.runs[i];
        rounds += w.rounds[i];
        odd += w.oddRounds[i];
        sorted.push_back(w.reads[i]);
    }
    std::sort(sorted.begin(), sorted.end());
    const auto n = double(std::max<size_t>(traversed, 1));
    const double mean = reads / n;
    const double rowPaid = paidPerLane(w, 8, 1), blockPaid = paidPerLane(w, 4, 2);
    const auto at = [&](double q) {
        return sorted.empty() ? 0u : sorted[std::min(sorted.size() - 1, size_t(q * sorted.size()))];
    };
    return fmt::format(
        "| {} | {} ({:.1f}%) | {:.1f} | {} / {} / {} | {:.1f} | {:.1f} | {:.2f} | {:.3f} | {:.1f} "
        "({:.2f}x) | {:.1f} ({:.2f}x) | {:.1f} ({:.0f}%) | {:.0f} s |\n",
        name, w.marched, 100.0 * double(w.marched) / double(w.reads.size()), mean, at(0.5),
        at(0.95), sorted.empty() ? 0u : sorted.back(), nodes / n, edges / n, rounds / n, odd / n,
        rowPaid, mean > 0 ? rowPaid / mean : 0.0, blockPaid, mean > 0 ? blockPaid / mean : 0.0,
        paired / n, nodes > 0 ? 100.0 * paired / nodes : 0.0, traceSeconds);
}

int run(const Options& o) {
    uint32_t width = 0, height = 0;
    if (std::sscanf(o.size.c_str(), "%ux%u", &width, &height) != 2 || width == 0 || height == 0) {
        fail("--size {}: expected WIDTHxHEIGHT", o.size);
    }
    minmax::validateMinmaxSettings(o.minmax);
    std::string out = fmt::format(
        "Walk statistics at {}x{}, shadow map {} (traced on the CPU), slices {}, columns {}, "
        "terms {}, outer column ratio {}\n\n"
        "| scene | marched pixels | texel reads a pixel | median / p95 / max | nodes a pixel | "
        "edges a pixel | rounds a pixel | rounds of seven edges a pixel | paid a lane, 8x1 "
        "groups | paid a lane, 4x2 groups | nodes from a sibling's texel a pixel (of the "
        "nodes) | map trace |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
        width, height, o.shadowSize, o.minmax.slices, o.minmax.columns, o.minmax.terms,
        o.minmax.outerColumnRatio);
    for (const std::string& name : o.scenes) {
        std::filesystem::path path = name;
        if (!std::filesystem::exists(path)) {
            path = std::filesystem::path(o.scenesDir) / (name + ".gltf");
        }
        const scene::Scene scene = scene::loadScene(path);
        const scene::LightProjection projection = scene::makeLightProjection(scene);
        const auto bvh = std::make_shared<const reference::TriangleBvh>(
            reference::TriangleBvh::fromScene(scene));
        const auto t0 = std::chrono::steady_clock::now();
        const std::vector<float> texels = reference::traceShadowMap(projection, o.shadowSize, *bvh);
        const double trace =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const reference::SurfaceDistance surfaces =
            scene.hasGeometry() ? reference::surfacesFromGeometry(bvh, scene.camera)
                                : reference::noSurfaces();
        const minmax::ShadowMapView map{&projection, o.shadowSize, texels};
        const PixelWalks walks = walkEveryPixel(scene, width, height, surfaces, map, o.minmax);
        out += row(path.stem().string(), walks, trace);
        std::fprintf(stderr, "volshadow-walk-stats: %s done\n", path.string().c_str());
    }
    std::fputs(out.c_str(), stdout);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{
        "volshadow-walk-stats: per traversed pixel, the min-max walk's texel reads, nodes, lit "
        "runs and rounds, and what a SIMD group of eight lanes pays for its longest walk, from the "
        "CPU "
        "twin of the GPU passes on a CPU-traced shadow map. Prints a markdown table."};
    app.add_option("scenes", o.scenes, "shipped scene names or .gltf paths")->capture_default_str();
    app.add_option("--scenes-dir", o.scenesDir, "folder of the shipped scenes")
        ->capture_default_str();
    app.add_option("--size", o.size, "WIDTHxHEIGHT")->capture_default_str();
    app.add_option("--shadow-size", o.shadowSize, "shadow map side (each cube face)")
        ->capture_default_str();
    app.add_option("--slices", o.minmax.slices)->capture_default_str();
    app.add_option("--columns", o.minmax.columns)->capture_default_str();
    app.add_option("--directional-columns", o.minmax.directionalColumns,
                   "a directional light's columns; 0 = --columns")
        ->capture_default_str();
    app.add_option("--terms", o.minmax.terms)->capture_default_str();
    app.add_option("--outer-column-ratio", o.minmax.outerColumnRatio)->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        return run(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volshadow-walk-stats: %s\n", e.what());
        return 1;
    }
}
