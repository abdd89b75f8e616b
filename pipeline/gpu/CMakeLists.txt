add_library(heliograph_gpu STATIC vk_check.cpp device.cpp buffer.cpp texture_pool.cpp compute.cpp gpu_timer.cpp host_memory.cpp)
target_include_directories(heliograph_gpu PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_gpu PUBLIC Vulkan::Vulkan heliograph_shaders fmt::fmt)
