#include "api/matrices.hpp"

#include <cmath>

#include "core/error.hpp"

namespace vs::api {

glm::dmat4 toGlm(const volshadow::Mat4& m) {
    glm::dmat4 out(0.0);
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            out[c][r] = m[size_t(c * 4 + r)];
        }
    }
    return out;
}

glm::dvec3 toGlm(const volshadow::Vec3& v) {
    return {v[0], v[1], v[2]};
}

void requireFinite(const volshadow::Mat4& m, const std::string& field) {
    for (size_t i = 0; i < m.size(); ++i) {
        if (!std::isfinite(m[i])) {
            failField(field + fmt::format("[{}][{}]", i / 4, i % 4), m[i], "must be finite");
        }
    }
}

glm::dvec3 row3(const glm::dmat4& m, int r) {
    return {m[0][r], m[1][r], m[2][r]};
}

}  // namespace vs::api
