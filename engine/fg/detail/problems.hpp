#pragma once
// Collects every declaration problem of a graph so that one compile() reports all of them.

#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"

namespace vs::fg::detail {

class Problems {
public:
    template <typename... Args>
    void add(fmt::format_string<Args...> format, Args&&... args) {
        list_.push_back(fmt::format(format, std::forward<Args>(args)...));
    }
    bool empty() const { return list_.empty(); }
    /// Throws vs::Error with all problems, one a line, if there are any.
    void throwIfAny() const;

private:
    std::vector<std::string> list_;
};

}  // namespace vs::fg::detail
