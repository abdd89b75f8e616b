find_package(Threads REQUIRED)
# The engine: stage graph, keys, artifact cache, file index, scheduler, progress. It knows no
# stage and no workflow; pipeline/turntable wires the stage kinds into the turntable plan.
add_library(heliograph_engine STATIC stage_key.cpp file_lock.cpp artifact_cache.cpp file_index.cpp graph.cpp
            executor.cpp progress.cpp gpu_context.cpp)
target_include_directories(heliograph_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_engine PUBLIC heliograph_core heliograph_gpu heliograph_shaders
                      nlohmann_json::nlohmann_json glm::glm fmt::fmt Threads::Threads)
