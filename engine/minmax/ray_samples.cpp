#include "minmax/ray_samples.hpp"

#include <algorithm>
#include <cmath>

#include "minmax/minmax_settings.hpp"

namespace vs::minmax {

RaySampleGrid raySampleGrid(const EpipolarSetup& setup, double yfov, double spacing) {
    if (!(spacing > 0.0)) {
        return {};
    }
    // The angle a pixel spans at the image centre: 2 tan(yfov / 2) / height radians.
    const double pixelAngle = 2.0 * std::tan(0.5 * yfov) / double(std::max(setup.height, 1u));
    const double range = std::max(setup.betaMax - setup.betaMin, 0.0);
    const double intervals = std::ceil(range / (pixelAngle * spacing));
    RaySampleGrid grid;
    grid.columns = uint32_t(std::clamp(intervals + 1.0, 2.0, double(kMaxTextureSide)));
    grid.betaStart = setup.betaMin;
    grid.betaStep = std::max(range / double(grid.columns - 1), 1e-9);
    grid.margin = 3.0 * spacing + 2.0;
    return grid;
}

}  // namespace vs::minmax
