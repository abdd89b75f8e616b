#include "pipeline/engine/gpu_context.h"

namespace heliograph::engine {

std::shared_ptr<gpu::Device> GpuContext::device() {
    std::lock_guard lock(mutex_);
    if (!device_) {
        device_ = gpu::Device::create(options_);
        pool_ = std::make_shared<gpu::TexturePool>(device_);
    }
    return device_;
}

std::shared_ptr<gpu::TexturePool> GpuContext::pool() {
    device();
    std::lock_guard lock(mutex_);
    return pool_;
}

bool GpuContext::created() const {
    std::lock_guard lock(mutex_);
    return device_ != nullptr;
}

}  // namespace heliograph::engine
