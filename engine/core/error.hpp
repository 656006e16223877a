#pragma once
// The one exception type of volshadow. Every message names where the problem is (a file and
// field, a pass and resource, a Vulkan call and source line) so that the user can act on it.

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace vs {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Throws vs::Error with a fmt-formatted message.
template <typename... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
    throw Error(fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace vs
