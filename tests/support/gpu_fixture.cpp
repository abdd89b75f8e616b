#include "tests/support/gpu_fixture.h"

namespace heliograph::test {

std::shared_ptr<gpu::Device> GpuTest::device() {
    static std::shared_ptr<gpu::Device> d = gpu::Device::create({});
    return d;
}

std::shared_ptr<gpu::TexturePool> GpuTest::pool() {
    static auto p = std::make_shared<gpu::TexturePool>(device());
    return p;
}

bake::Baker& GpuTest::baker() {
    static bake::Baker b(device(), pool());
    return b;
}

}  // namespace heliograph::test
