#pragma once
// The scattering tables in the layout the traversal reads: four SVD terms per RGBA texel.
// On lavapipe a texture read costs about as much as a ray-march step, and a lit run reads
// the prefix sums at both ends, so the layout decides the pass's cost: with one texel per
// term and channel a run of 4 terms took 16 reads; packed it takes 4.
//
// Lane group (c, g) holds terms 4g .. 4g+3 of channel c in R, G, B, A, at table row
// c * groups + g (groups = ceil(terms / 4)); lanes past the last term hold 0. Only the
// channels that differ are stored:
//   kernelChannels  1 when every channel has one sigma_t (ScatteringTables::sharedKernel):
//                   B and Gamma are stored once and `scale` carries each channel's
//                   sigma_s I0; 3 otherwise. Either way B is normalised to a largest
//                   magnitude of 1 and `scale` multiplies the sums back at the end.
//   sumChannels     the channels summed apart: the kernel's, or 3 when a projector texture
//                   colours T (a spot light's falloff alone is grey).

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "minmax/scattering_tables.hpp"

namespace vs::passes {

struct GpuTables {
    uint32_t groups = 0;
    uint32_t kernelChannels = 1;
    uint32_t sumChannels = 1;
    glm::vec3 scale{1.0f};
    uint32_t betaTableSize = 0, columns = 0;
    std::vector<float> b;            ///< RGBA32F, betaTableSize x (kernelChannels * groups)
    std::vector<float> p;            ///< RGBA32F, (columns + 1) x (kernelChannels * groups)
    std::vector<float> gammaColumn;  ///< RGBA32F, columns x (kernelChannels * groups)
};

/// The channels summed apart (`sumChannels` above).
inline uint32_t sumChannelsFor(bool sharedKernel, bool colouredLight) {
    return colouredLight || !sharedKernel ? 3 : 1;
}

/// `colouredLight`: T has colour (a projector texture), so the sums keep three channels.
GpuTables packTables(const minmax::ScatteringTables& tables, bool colouredLight);

}  // namespace vs::passes
