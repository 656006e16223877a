#pragma once
// Pipelines made on first use and kept: a frame only compiles the variants its passes
// actually record, and building or printing a graph compiles nothing.

#include <map>
#include <memory>
#include <string>

#include "vk/pipeline.hpp"

namespace vs::vk {

class PipelineLibrary {
public:
    explicit PipelineLibrary(Context& context) : context_(context) {}

    /// The pipeline for `desc`, keyed by its shaders, attachment formats and blend (descs that
    /// agree on those must agree on the rest).
    const Pipeline& graphics(const GraphicsPipelineDesc& desc);
    const Pipeline& compute(const ComputePipelineDesc& desc);
    Context& context() { return context_; }

private:
    Context& context_;
    std::map<std::string, std::unique_ptr<Pipeline>> pipelines_;
};

}  // namespace vs::vk
