#pragma once
// Short, stable names for the Vulkan enums and bits that dumps and messages print. Bits the
// project does not use print as hex, so a dump never hides a bit.

#include <string>

#include <vulkan/vulkan_core.h>

#include "fg/frame_graph.hpp"

namespace vs::fg::detail {

std::string stageNames(VkPipelineStageFlags2 stages);  ///< "fragment|compute", "none"
std::string accessNames(VkAccessFlags2 access);        ///< "sampled-read", "none"
std::string layoutName(VkImageLayout layout);          ///< "SHADER_READ_ONLY"
std::string formatName(VkFormat format);               ///< "R16G16B16A16_SFLOAT"
std::string usageNames(VkImageUsageFlags usage);       ///< "sampled|color-attachment"
std::string descText(const ImageDesc& desc);           ///< "512x256 R32_SFLOAT mips=3"
std::string loadOpName(LoadOp load);

}  // namespace vs::fg::detail
