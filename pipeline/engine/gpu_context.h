// The GPU a run may use, created on first demand: a run whose stages are all cached never
// creates a Vulkan device. Also holds per-device services stages share (a Baker, a renderer),
// built once by whichever stage asks first, and the lane that serialises GPU stages: there is
// one device and one queue, and the bake pipelines keep per-dispatch state.
#pragma once

#include "pipeline/gpu/device.h"
#include "pipeline/gpu/texture_pool.h"

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <typeindex>

namespace heliograph::engine {

class GpuContext {
public:
    explicit GpuContext(gpu::DeviceOptions options = {}) : options_(std::move(options)) {}

    std::shared_ptr<gpu::Device> device();
    std::shared_ptr<gpu::TexturePool> pool();
    bool created() const;

    // The shared T for this device, built by `make` on first use.
    template <typename T>
    std::shared_ptr<T> service(const std::function<std::shared_ptr<T>()>& make) {
        std::lock_guard lock(servicesMutex_);
        auto& slot = services_[std::type_index(typeid(T))];
        if (!slot) slot = make();
        return std::static_pointer_cast<T>(slot);
    }

    std::mutex& lane() { return lane_; }

private:
    gpu::DeviceOptions options_;
    mutable std::mutex mutex_;
    std::shared_ptr<gpu::Device> device_;
    std::shared_ptr<gpu::TexturePool> pool_;
    std::mutex servicesMutex_;
    std::map<std::type_index, std::shared_ptr<void>> services_;
    std::mutex lane_;
};

}  // namespace heliograph::engine
