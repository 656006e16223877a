#include "fg/detail/order.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <queue>

#include <fmt/format.h>

#include "core/error.hpp"

namespace vs::fg::detail {
namespace {

struct Edges {
    std::vector<std::vector<uint32_t>> out;
    std::vector<std::vector<uint32_t>> in;
    std::map<std::pair<uint32_t, uint32_t>, std::string> why;

    void add(uint32_t from, uint32_t to, std::string reason) {
        if (from == to || why.count({from, to}) != 0) {
            return;
        }
        out[from].push_back(to);
        in[to].push_back(from);
        why.emplace(std::make_pair(from, to), std::move(reason));
    }
};

Edges dependencies(const Declarations& decl, const Plan& plan) {
    Edges edges;
    edges.out.resize(decl.passes.size());
    edges.in.resize(decl.passes.size());
    const auto name = [&](uint32_t p) { return decl.passes[p].name; };
    for (const auto& [key, info] : plan.versions.entries) {
        const ImageHandle version{key.first, key.second};
        for (uint32_t reader : info.readers) {
            if (!plan.alive[reader]) {
                continue;
            }
            const bool continues = reader == info.writer;
            if (info.producer != kNoPass && plan.alive[info.producer]) {
                edges.add(info.producer, reader,
                          fmt::format("\"{}\" {} {}, which \"{}\" writes", name(reader),
                                      continues ? "writes over" : "reads",
                                      versionLabel(decl, version), name(info.producer)));
            }
            if (!continues && info.writer != kNoPass && plan.alive[info.writer]) {
                edges.add(reader, info.writer,
                          fmt::format("\"{}\" overwrites {}, which \"{}\" reads", name(info.writer),
                                      versionLabel(decl, version), name(reader)));
            }
        }
    }
    return edges;
}

[[noreturn]] void failCycle(const Declarations& decl, const Edges& edges,
                            const std::vector<bool>& remaining) {
    // Every pass left over has a predecessor that is left over too, so walking predecessors
    // must come back to a pass already seen: that stretch is a cycle.
    uint32_t start = 0;
    while (!remaining[start]) {
        ++start;
    }
    std::vector<uint32_t> walk{start};
    std::vector<uint32_t> cycle;
    for (;;) {
        uint32_t next = kNoPass;
        for (uint32_t pred : edges.in[walk.back()]) {
            if (remaining[pred] && pred < next) {
                next = pred;
            }
        }
        auto seen = std::find(walk.begin(), walk.end(), next);
        if (seen != walk.end()) {
            cycle.assign(seen, walk.end());
            break;
        }
        walk.push_back(next);
    }
    // The walk went backwards along dependencies; print it in run direction, from the pass
    // added first.
    std::reverse(cycle.begin(), cycle.end());
    std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
    std::string path;
    std::string reasons;
    for (size_t i = 0; i < cycle.size(); ++i) {
        const uint32_t from = cycle[i];
        const uint32_t to = cycle[(i + 1) % cycle.size()];
        path += fmt::format("\"{}\" -> ", decl.passes[from].name);
        reasons += (i > 0 ? "; " : "") + edges.why.at({from, to});
    }
    path += fmt::format("\"{}\"", decl.passes[cycle.front()].name);
    fail(
        "frame graph: passes {} form a cycle ({}); no order can run them, so break one of "
        "these dependencies (for instance write a new image instead of overwriting one that "
        "another pass still reads)",
        path, reasons);
}

}  // namespace

void order(const Declarations& decl, Plan& plan) {
    const Edges edges = dependencies(decl, plan);
    const uint32_t passCount = static_cast<uint32_t>(decl.passes.size());
    std::vector<uint32_t> indegree(passCount, 0);
    std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> ready;
    for (uint32_t p = 0; p < passCount; ++p) {
        indegree[p] = static_cast<uint32_t>(edges.in[p].size());
        if (plan.alive[p] && indegree[p] == 0) {
            ready.push(p);
        }
    }
    plan.order.clear();
    while (!ready.empty()) {
        const uint32_t p = ready.top();
        ready.pop();
        plan.order.push_back(p);
        for (uint32_t next : edges.out[p]) {
            if (--indegree[next] == 0) {
                ready.push(next);
            }
        }
    }
    std::vector<bool> remaining = plan.alive;
    for (uint32_t p : plan.order) {
        remaining[p] = false;
    }
    if (std::find(remaining.begin(), remaining.end(), true) != remaining.end()) {
        failCycle(decl, edges, remaining);
    }
}

}  // namespace vs::fg::detail
