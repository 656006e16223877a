#include "passes/minmax/minmax_forms.hpp"

namespace vs::passes {

std::optional<MinmaxPass> minmaxPassNamed(std::string_view name) {
    for (size_t i = 0; i < kMinmaxPassNames.size(); ++i) {
        if (kMinmaxPassNames[i] == name) {
            return static_cast<MinmaxPass>(i);
        }
    }
    return std::nullopt;
}

}  // namespace vs::passes
