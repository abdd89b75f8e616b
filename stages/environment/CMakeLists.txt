add_library(heliograph_environment INTERFACE)
target_include_directories(heliograph_environment INTERFACE ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_environment INTERFACE heliograph_gpu)

# The environment stage kinds (LoadEnvironment, SkyLight, SkyTexture, IblEnvironment, LightProbe,
# BrdfLut) for the engine; heliograph_environment above stays the plain type.
add_library(heliograph_environment_stages STATIC environment_artifact.cpp environment_stages.cpp)
target_include_directories(heliograph_environment_stages PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_environment_stages PUBLIC heliograph_engine heliograph_bake heliograph_environment
                      PRIVATE heliograph_ktx2 heliograph_image fmt::fmt)
