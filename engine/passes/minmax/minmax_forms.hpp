#pragma once
// Which form, fragment (the DX9 profile) or compute, each logical pass of the min-max method
// runs in. Every logical pass declares the same outputs in both forms, so any mix is a valid
// graph: `--path` sets them all, `--pass-form NAME=FORM` one of them.
//
//   rectify     S (and T)                   fragment: one pass        compute: one dispatch
//   tree        every level of the tree     fragment: one pass a level and a merge;
//                                           compute: one dispatch, a workgroup a row
//   prefix      a spot light's per-row sums fragment: init + log-step passes;
//                                           compute: one dispatch, a workgroup scan a row
//   scatter     the walk                    one pass or dispatch
//   epipole     the epipole march           one pass or dispatch
//   unshadowed  the unshadowed scatter      one pass or dispatch

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "fg/frame_graph.hpp"

namespace vs::passes {

enum class MinmaxPass : size_t { Rectify, Tree, Prefix, Scatter, Epipole, Unshadowed };
inline constexpr size_t kMinmaxPassCount = 6;

/// The names `--pass-form` takes, in MinmaxPass order.
inline constexpr std::array<std::string_view, kMinmaxPassCount> kMinmaxPassNames{
    "rectify", "tree", "prefix", "scatter", "epipole", "unshadowed"};

std::optional<MinmaxPass> minmaxPassNamed(std::string_view name);

struct MinmaxForms {
    std::array<fg::PassForm, kMinmaxPassCount> forms;

    /// Every pass in `form`.
    static MinmaxForms all(fg::PassForm form) {
        MinmaxForms out;
        out.forms.fill(form);
        return out;
    }
    fg::PassForm operator[](MinmaxPass pass) const { return forms[static_cast<size_t>(pass)]; }
    fg::PassForm& operator[](MinmaxPass pass) { return forms[static_cast<size_t>(pass)]; }
};

/// The form of every pass that has two: the ray march's and each min-max pass's.
struct PassForms {
    fg::PassForm raymarch = fg::PassForm::Fragment;
    MinmaxForms minmax = MinmaxForms::all(fg::PassForm::Fragment);
};

/// `path` for every pass, then `overrides` by name ("raymarch" or a kMinmaxPassNames entry:
/// `--pass-form NAME=FORM`, volshadow::Settings::passForms). Throws vs::Error naming `field`
/// ("passForms", "settings.passForms") for another name, or a form other than fragment or
/// compute (in `path` too).
PassForms passFormsOf(fg::PassForm path, const std::map<std::string, fg::PassForm>& overrides,
                      std::string_view field);

}  // namespace vs::passes
