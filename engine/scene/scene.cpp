#include "scene/scene.hpp"

namespace vs::scene {

const char* toString(LightType type) {
    switch (type) {
        case LightType::Point:
            return "point";
        case LightType::Spot:
            return "spot";
        case LightType::Directional:
            return "directional";
    }
    return "unknown";
}

}  // namespace vs::scene
