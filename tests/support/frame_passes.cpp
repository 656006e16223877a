#include "support/frame_passes.hpp"

#include <algorithm>
#include <utility>

namespace vs::test {

Frame frameOf(render::FrameResult result) {
    Frame frame{std::move(result.image), {}};
    for (const vk::PassTime& pass : result.passes) {
        frame.passes.push_back(pass.name);
    }
    return frame;
}

bool hasPass(const Frame& frame, const std::string& prefix) {
    return std::any_of(frame.passes.begin(), frame.passes.end(),
                       [&](const std::string& name) { return name.rfind(prefix, 0) == 0; });
}

}  // namespace vs::test
