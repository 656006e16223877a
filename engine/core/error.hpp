#pragma once
// The one exception type of volshadow, the public volshadow::Error (include/volshadow/error.hpp).
// Every message names where the problem is (a file and field, a pass and resource, a Vulkan
// call and source line) so that the user can act on it.

#include <string>

#include <fmt/format.h>

#include "volshadow/error.hpp"

namespace vs {

using Error = volshadow::Error;

/// Throws vs::Error with a fmt-formatted message.
template <typename... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
    throw Error(fmt::format(format, std::forward<Args>(args)...));
}

/// Throws the vs::Error of one API field: "<field> = <value>: <problem>".
template <typename Value, typename... Args>
[[noreturn]] void failField(std::string field, const Value& value,
                            fmt::format_string<Args...> problem, Args&&... args) {
    throw Error(std::move(field), fmt::format("{}", value),
                fmt::format(problem, std::forward<Args>(args)...));
}

}  // namespace vs
