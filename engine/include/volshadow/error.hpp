#pragma once
// The one exception type of volshadow. Every message names where the problem is: the API
// field ("light.outerConeAngle"), the file and JSON field, the pass and resource, or the
// Vulkan call and source line, then the value and what is wrong with it.

#include <stdexcept>
#include <string>

namespace volshadow {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    /// An error about one field: what() reads "<field> = <value>: <problem>", and the parts
    /// stay readable, so that a caller can word it in its own terms (a command-line flag).
    Error(std::string field, std::string value, std::string problem)
        : std::runtime_error(field + " = " + value + ": " + problem),
          field_(std::move(field)),
          value_(std::move(value)),
          problem_(std::move(problem)) {}

    /// The field the error is about ("" when it is not about one field).
    const std::string& field() const { return field_; }
    const std::string& value() const { return value_; }
    const std::string& problem() const { return problem_; }

private:
    std::string field_;
    std::string value_;
    std::string problem_;
};

}  // namespace volshadow
