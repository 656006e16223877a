#include "passes/geometry_settings.hpp"

namespace vs::passes {

const char* toString(DrawBatching batching) {
    return batching == DrawBatching::PerMaterial ? "material" : "node";
}

}  // namespace vs::passes
