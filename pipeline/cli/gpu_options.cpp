#include "pipeline/cli/commands.h"
#include "pipeline/gpu/device.h"

#include <cstdio>

namespace heliograph::cli {

void addGpuOptions(CLI::App& cmd, GpuOptions& o) {
    cmd.add_option("--device", o.device,
                   "Vulkan device by index or name substring (default: $HELIOGRAPH_DEVICE, else a GPU, else lavapipe)");
    cmd.add_flag("--validation", o.validation, "enable the Khronos validation layers (also HELIOGRAPH_VALIDATION=1)");
}

int gpuExitStatus(const gpu::Device& device) {
    if (!device.validationErrors()) return 0;
    std::fprintf(stderr, "heliograph: %llu Vulkan validation errors\n", (unsigned long long)device.validationErrors());
    return 1;
}

}  // namespace heliograph::cli
