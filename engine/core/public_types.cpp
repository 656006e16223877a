// The names of the public API's enums (include/volshadow/types.hpp), used in messages, dumps
// and command-line values alike.
#include "volshadow/types.hpp"

namespace volshadow {

const char* toString(PassForm form) {
    switch (form) {
        case PassForm::Fragment:
            return "fragment";
        case PassForm::Compute:
            return "compute";
        case PassForm::Transfer:
            return "transfer";
    }
    return "unknown";
}

const char* toString(Method method) {
    switch (method) {
        case Method::Raymarch:
            return "raymarch";
        case Method::Minmax:
            return "minmax";
    }
    return "unknown";
}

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

}  // namespace volshadow
