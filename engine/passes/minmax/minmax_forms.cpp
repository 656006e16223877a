#include "passes/minmax/minmax_forms.hpp"

#include "core/error.hpp"

namespace vs::passes {

std::optional<MinmaxPass> minmaxPassNamed(std::string_view name) {
    for (size_t i = 0; i < kMinmaxPassNames.size(); ++i) {
        if (kMinmaxPassNames[i] == name) {
            return static_cast<MinmaxPass>(i);
        }
    }
    return std::nullopt;
}

PassForms passFormsOf(fg::PassForm path, const std::map<std::string, fg::PassForm>& overrides,
                      std::string_view field) {
    const auto twoForms = [](fg::PassForm form) {
        return form == fg::PassForm::Fragment || form == fg::PassForm::Compute;
    };
    if (!twoForms(path)) {
        failField(std::string(field), toString(path), "the path must be fragment or compute");
    }
    PassForms forms{.raymarch = path, .minmax = MinmaxForms::all(path)};
    for (const auto& [name, form] : overrides) {
        const std::optional<MinmaxPass> pass = minmaxPassNamed(name);
        if (name != "raymarch" && !pass) {
            failField(std::string(field), name,
                      "is not a pass with two forms (raymarch, rectify, tree, prefix, scatter, "
                      "epipole, unshadowed)");
        }
        if (!twoForms(form)) {
            failField(std::string(field), name, "the form must be fragment or compute");
        }
        if (pass) {
            forms.minmax[*pass] = form;
        } else {
            forms.raymarch = form;
        }
    }
    return forms;
}

}  // namespace vs::passes
