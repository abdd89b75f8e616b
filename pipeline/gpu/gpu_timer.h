// Per-pass GPU time from timestamp queries: scope(cmd, "irradiance") ... end(cmd); after the
// submission completes, results() gives milliseconds per named scope.
#pragma once

#include "pipeline/gpu/device.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace heliograph::gpu {

class GpuTimer {
public:
    explicit GpuTimer(std::shared_ptr<const Device> device, std::uint32_t maxScopes = 64);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    void reset(VkCommandBuffer cmd);  // record before the first scope
    void begin(VkCommandBuffer cmd, const std::string& name);
    void end(VkCommandBuffer cmd);
    // Milliseconds per scope in recording order; empty when the device cannot time.
    std::vector<std::pair<std::string, double>> results() const;

private:
    std::shared_ptr<const Device> device_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    std::uint32_t capacity_ = 0;
    std::vector<std::string> names_;
    bool open_ = false;
};

}  // namespace heliograph::gpu
