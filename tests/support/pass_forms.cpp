#include "support/pass_forms.hpp"

#include <algorithm>
#include <regex>
#include <sstream>

#include <fmt/format.h>

namespace vs::test {

std::vector<RanPass> passesThatRan(const std::string& graphText) {
    static const std::regex line(R"re(^pass \d+ "([^"]*)" (fragment|compute)\b)re");
    std::vector<RanPass> passes;
    std::istringstream in(graphText);
    for (std::string text; std::getline(in, text);) {
        std::smatch match;
        if (std::regex_search(text, match, line)) {
            passes.push_back({match[1].str(), match[2] == "compute" ? fg::PassForm::Compute
                                                                    : fg::PassForm::Fragment});
        }
    }
    return passes;
}

::testing::AssertionResult ranInForm(const render::FrameResult& frame, const std::string& pass,
                                     fg::PassForm form) {
    const std::vector<RanPass> passes = passesThatRan(frame.graphText);
    std::string ran;
    for (const RanPass& p : passes) {
        ran += fmt::format(" \"{}\" {};", p.name, fg::toString(p.form));
    }
    const auto planned = std::find_if(passes.begin(), passes.end(),
                                      [&](const RanPass& p) { return p.name == pass; });
    if (planned == passes.end()) {
        return ::testing::AssertionFailure() << "the graph runs no pass \"" << pass << "\"; it ran"
                                             << (ran.empty() ? " none" : ran);
    }
    if (planned->form != form) {
        return ::testing::AssertionFailure()
               << "\"" << pass << "\" ran in " << fg::toString(planned->form) << " form, not "
               << fg::toString(form) << "; the graph ran" << ran;
    }
    const bool timed = std::any_of(frame.passes.begin(), frame.passes.end(),
                                   [&](const vk::PassTime& t) { return t.name == pass; });
    if (!timed) {
        return ::testing::AssertionFailure()
               << "\"" << pass << "\" is in the graph but the GPU timer measured no such pass";
    }
    return ::testing::AssertionSuccess();
}

}  // namespace vs::test
