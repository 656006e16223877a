#include "vk/gpu_timer.hpp"

#include "core/error.hpp"
#include "vk/check.hpp"
#include "vk/context.hpp"

namespace vs::vk {

GpuTimer::GpuTimer(Context& context, uint32_t maxPasses)
    : device_(context.device()),
      allocator_(context.allocator()),
      periodNs_(context.properties().limits.timestampPeriod),
      capacity_(maxPasses) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2 * maxPasses;
    VK_CHECK(vkCreateQueryPool(device_, &info, allocator_, &pool_));
}

GpuTimer::~GpuTimer() {
    vkDestroyQueryPool(device_, pool_, allocator_);
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    vkCmdResetQueryPool(cmd, pool_, 0, 2 * capacity_);
    names_.clear();
}

void GpuTimer::begin(VkCommandBuffer cmd, const std::string& name, bool compute) {
    if (names_.size() >= capacity_) {
        fail("GpuTimer: more than {} timed passes in one frame (at '{}')", capacity_, name);
    }
    const auto index = static_cast<uint32_t>(names_.size());
    names_.push_back(name);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 2 * index);
    if (compute) {
        VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.memoryBarrierCount = 1;
        dependency.pMemoryBarriers = &barrier;
        vkCmdPipelineBarrier2(cmd, &dependency);
    }
}

void GpuTimer::end(VkCommandBuffer cmd) {
    const auto index = static_cast<uint32_t>(names_.size() - 1);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 2 * index + 1);
}

std::vector<PassTime> GpuTimer::results() const {
    std::vector<PassTime> out;
    if (names_.empty()) {
        return out;
    }
    std::vector<uint64_t> ticks(2 * names_.size());
    VK_CHECK(vkGetQueryPoolResults(device_, pool_, 0, static_cast<uint32_t>(ticks.size()),
                                   ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    for (size_t i = 0; i < names_.size(); ++i) {
        const double ns = static_cast<double>(ticks[2 * i + 1] - ticks[2 * i]) * periodNs_;
        out.push_back({names_[i], ns * 1e-6});
    }
    return out;
}

}  // namespace vs::vk
