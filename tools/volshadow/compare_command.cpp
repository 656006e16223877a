// `volshadow compare`: the image metric the tests use, for people comparing renders.

#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "image/compare.hpp"
#include "image/image_io.hpp"

namespace vs::cli {

namespace {
struct CompareOptions {
    std::string image;
    std::string reference;
    std::string diff;
};
}  // namespace

RunFn addCompareCommand(CLI::App& app) {
    auto o = std::make_shared<CompareOptions>();
    CLI::App* command = app.add_subcommand(
        "compare",
        "compare an image with a reference: relative L1 = sum|a-r| / sum|r|, max "
        "|a-r|, RMSE, NaN/Inf counts");
    command->add_option("image", o->image, "image to check (.exr)")->required();
    command->add_option("reference", o->reference, "reference image (.exr)")->required();
    command->add_option("--diff", o->diff, "write |a - r| to this image");
    return [o] {
        const FloatImage a = readImage(o->image);
        const FloatImage r = readImage(o->reference);
        const ImageDiff diff = compareImages(a, r);
        fmt::print("relative_l1 {:.6g}\nmax_abs {:.6g} at {},{}\nrmse {:.6g}\nnon_finite {} {}\n",
                   diff.relativeL1, diff.maxAbs, diff.worstX, diff.worstY, diff.rmse,
                   diff.nonFiniteA, diff.nonFiniteR);
        if (!o->diff.empty()) {
            writeImage(o->diff, diffImage(a, r));
        }
        return diff.nonFiniteA == 0 ? kExitOk : kExitError;
    };
}

}  // namespace vs::cli
