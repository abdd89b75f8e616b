#include "pipeline/gpu/gpu_timer.h"

#include "pipeline/gpu/vk_check.h"

#include <stdexcept>

namespace heliograph::gpu {

GpuTimer::GpuTimer(std::shared_ptr<const Device> device, std::uint32_t maxScopes)
    : device_(std::move(device)), capacity_(maxScopes) {
    if (device_->timestampPeriodNs() <= 0) return;
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = 2 * capacity_;
    VK_CHECK(vkCreateQueryPool(device_->handle(), &qi, nullptr, &pool_));
}

GpuTimer::~GpuTimer() {
    if (pool_) vkDestroyQueryPool(device_->handle(), pool_, nullptr);
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    names_.clear();
    if (pool_) vkCmdResetQueryPool(cmd, pool_, 0, 2 * capacity_);
}

void GpuTimer::begin(VkCommandBuffer cmd, const std::string& name) {
    if (open_) throw std::logic_error("GpuTimer scope '" + names_.back() + "' is still open");
    if (names_.size() >= capacity_) throw std::logic_error("GpuTimer has no room for scope " + name);
    names_.push_back(name);
    open_ = true;
    if (pool_)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_,
                             static_cast<std::uint32_t>(2 * (names_.size() - 1)));
}

void GpuTimer::end(VkCommandBuffer cmd) {
    if (!open_) throw std::logic_error("GpuTimer::end without begin");
    open_ = false;
    if (pool_)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_,
                             static_cast<std::uint32_t>(2 * (names_.size() - 1) + 1));
}

std::vector<std::pair<std::string, double>> GpuTimer::results() const {
    std::vector<std::pair<std::string, double>> out;
    if (!pool_ || names_.empty()) return out;
    std::vector<std::uint64_t> ticks(2 * names_.size());
    VK_CHECK(vkGetQueryPoolResults(device_->handle(), pool_, 0, static_cast<std::uint32_t>(ticks.size()),
                                   ticks.size() * sizeof(std::uint64_t), ticks.data(), sizeof(std::uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double period = device_->timestampPeriodNs();
    for (std::size_t i = 0; i < names_.size(); ++i)
        out.emplace_back(names_[i], double(ticks[2 * i + 1] - ticks[2 * i]) * period * 1e-6);
    return out;
}

}  // namespace heliograph::gpu
