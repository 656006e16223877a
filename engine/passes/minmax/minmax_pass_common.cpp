#include <fmt/format.h>

#include "passes/minmax/minmax_pass_list.hpp"

namespace vs::passes::minmax_pass {

const fg::Access kStorageReadWriteCompute{
    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
    VK_IMAGE_LAYOUT_GENERAL, "storage-read-write-compute"};

const fg::Access& sampledIn(fg::PassForm form) {
    return form == fg::PassForm::Compute ? fg::access::kSampledCompute
                                         : fg::access::kSampledFragment;
}

std::string shaderFor(std::string_view name, fg::PassForm form) {
    return fmt::format("minmax/{}.{}", name, form == fg::PassForm::Compute ? "comp" : "frag");
}

void writeUniforms(vk::ShaderWrites& writes, const Env& env) {
    writes.uniformBuffer("frame", env.resources.frameUniforms, 0, env.resources.frameUniformBytes);
    writes.uniformBuffer("mm", env.minmax.uniformBuffer(), 0, sizeof(MinmaxUniforms));
}

const vk::Pipeline& pipelineFor(const Env& env, const std::string& shader, fg::PassForm form,
                                std::vector<VkFormat> colorFormats) {
    if (form == fg::PassForm::Compute) {
        return env.resources.pipelines.compute({.shader = shader});
    }
    return env.resources.pipelines.graphics(
        {.fragmentShader = shader, .colorFormats = std::move(colorFormats)});
}

const vk::Pipeline& maskedPipelineFor(const Env& env, const std::string& shader, PixelMaskUse use,
                                      std::vector<VkFormat> colorFormats) {
    const bool mark = use == PixelMaskUse::Mark;
    return env.resources.pipelines.graphics(
        {.fragmentShader = shader,
         .colorFormats = std::move(colorFormats),
         .depthFormat = kPixelMaskFormat,
         .depthTest = true,
         .depthWrite = mark,
         .depthCompare = mark ? VK_COMPARE_OP_ALWAYS : VK_COMPARE_OP_LESS});
}

}  // namespace vs::passes::minmax_pass
