// `volshadow shaders`: the DX9 profile report of every shader built into the binary.

#include <fmt/format.h>

#include "commands.hpp"
#include "core/shader_library.hpp"
#include "dx9/spirv_checker.hpp"

namespace vs::cli {

RunFn addShadersCommand(CLI::App& app) {
    app.add_subcommand("shaders",
                       "check every fragment-path shader against the DX9 profile and list "
                       "instruction counts; exits 1 on a violation");
    return [] {
        const std::vector<dx9::ShaderReport> reports = dx9::checkFragmentPath(engineShaders());
        fmt::print("{}", dx9::profileTable(reports));
        for (const dx9::ShaderReport& report : reports) {
            if (!report.ok()) {
                fmt::print(stderr, "{}", report.describe());
                return kExitError;
            }
        }
        return kExitOk;
    };
}

}  // namespace vs::cli
