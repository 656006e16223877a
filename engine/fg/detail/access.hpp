#pragma once
// Classification of synchronization2 access bits, shared by validation, barriers and
// transient usage.

#include <vulkan/vulkan_core.h>

#include "fg/frame_graph.hpp"

namespace vs::fg::detail {

using vk::kWriteAccessMask;

/// Access bits that mean storage-image (unordered) access, which the DX9 profile forbids.
inline constexpr VkAccessFlags2 kStorageAccessMask = VK_ACCESS_2_SHADER_WRITE_BIT |
                                                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                                                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT;

/// Stages a DX9-class part does not have.
inline constexpr VkPipelineStageFlags2 kNonDx9StageMask =
    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_GEOMETRY_SHADER_BIT |
    VK_PIPELINE_STAGE_2_TESSELLATION_CONTROL_SHADER_BIT |
    VK_PIPELINE_STAGE_2_TESSELLATION_EVALUATION_SHADER_BIT |
    VK_PIPELINE_STAGE_2_TASK_SHADER_BIT_EXT | VK_PIPELINE_STAGE_2_MESH_SHADER_BIT_EXT |
    VK_PIPELINE_STAGE_2_RAY_TRACING_SHADER_BIT_KHR;

/// The image usage a declared access needs.
VkImageUsageFlags usageOf(const Access& access);

/// `a` covers `b`: every stage and access bit of b is in a.
inline bool covers(const Access& a, const Access& b) {
    return (b.stage & ~a.stage) == 0 && (b.access & ~a.access) == 0;
}

}  // namespace vs::fg::detail
