// A Vulkan device, texture pool and Baker shared by the GPU tests of one test binary (device
// creation under the validation layers costs ~0.1 s; one per process is enough). Each test
// fails if the validation layers reported an error while it ran.
#pragma once

#include "pipeline/gpu/device.h"
#include "pipeline/gpu/texture_pool.h"
#include "stages/bake/baker.h"

#include <gtest/gtest.h>

#include <memory>

namespace heliograph::test {

class GpuTest : public ::testing::Test {
protected:
    static std::shared_ptr<gpu::Device> device();
    static std::shared_ptr<gpu::TexturePool> pool();
    static bake::Baker& baker();

    void SetUp() override { errorsBefore_ = device()->validationErrors(); }
    void TearDown() override {
        EXPECT_EQ(device()->validationErrors(), errorsBefore_) << "Vulkan validation errors during this test";
    }

private:
    std::uint64_t errorsBefore_ = 0;
};

}  // namespace heliograph::test
