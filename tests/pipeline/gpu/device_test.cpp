#include "pipeline/core/error.h"
#include "pipeline/gpu/device.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace heliograph::gpu {
namespace {

std::vector<PhysicalDeviceInfo> fakeDevices() {
    return {{0, "llvmpipe (LLVM 15.0.6, 256 bits)", "cpu", "llvmpipe", "", 0},
            {1, "NVIDIA H100 80GB HBM3", "discrete", "NVIDIA", "", 0}};
}

TEST(ChoosePhysicalDevice, PrefersADiscreteGpuThenFallsBackToWhatExists) {
    EXPECT_EQ(choosePhysicalDevice(fakeDevices(), ""), 1u);
    std::vector<PhysicalDeviceInfo> onlyCpu = {fakeDevices()[0]};
    EXPECT_EQ(choosePhysicalDevice(onlyCpu, ""), 0u);  // lavapipe when it is the only device
}

TEST(ChoosePhysicalDevice, SelectsByIndexOrCaseInsensitiveName) {
    EXPECT_EQ(choosePhysicalDevice(fakeDevices(), "0"), 0u);
    EXPECT_EQ(choosePhysicalDevice(fakeDevices(), "h100"), 1u);
    EXPECT_EQ(choosePhysicalDevice(fakeDevices(), "LLVMPIPE"), 0u);
    EXPECT_THROW(choosePhysicalDevice(fakeDevices(), "7"), std::invalid_argument);
    EXPECT_THROW(choosePhysicalDevice(fakeDevices(), "radeon"), std::invalid_argument);
    EXPECT_THROW(choosePhysicalDevice({}, ""), std::invalid_argument);
}

TEST(Device, CreatesHeadlessOnWhatTheLoaderOffers) {
    auto d = Device::create({});
    EXPECT_NE(d->handle(), VK_NULL_HANDLE);
    EXPECT_GE(d->properties().limits.maxBoundDescriptorSets, 4u);
    EXPECT_GT(d->deviceLocalHeapBytes(), 0u);
    // A --device that matches nothing is the user's mistake (exit 2), named as the option.
    EXPECT_THROW(Device::create({"no-such-device-name"}), InputError);
}

}  // namespace
}  // namespace heliograph::gpu
