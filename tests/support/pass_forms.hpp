#pragma once
// Which form each pass of a rendered frame ran in, for the parity tests (fragment against
// compute): two identical images prove nothing when the setting that picks the form is ignored,
// so each such test asserts from the frame itself that the form it compares ran.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fg/frame_graph.hpp"
#include "render/renderer.hpp"

namespace vs::test {

struct RanPass {
    std::string name;
    fg::PassForm form;
};

/// The passes that run, in order, as a compiled graph's text dump lists them
/// (FrameGraph::dumpText, FrameResult::graphText: lines `pass N "name" form`).
std::vector<RanPass> passesThatRan(const std::string& graphText);

/// Success when `frame` ran the pass `pass` in `form`: its compiled graph runs the pass in that
/// form, and the GPU timer measured a pass of that name (it was recorded, not only planned).
/// The message lists every pass that ran, with its form.
::testing::AssertionResult ranInForm(const render::FrameResult& frame, const std::string& pass,
                                     fg::PassForm form);

}  // namespace vs::test
