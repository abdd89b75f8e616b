# RenderScene: PBR turntables on Vulkan (dynamic rendering, MSAA, shadow map, split-sum IBL).
add_library(heliograph_render STATIC
  turntable.cpp
  render_plan.cpp
  frame_data.cpp
  gpu_scene.cpp
  pipelines.cpp
  shadow_casters.cpp
  attachments.cpp
  view_setup.cpp
  tonemap.cpp
  visibility_pass.cpp
  backface_clusters.cpp)
target_include_directories(heliograph_render PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_render
  PUBLIC heliograph_environment heliograph_gpu heliograph_scene heliograph_core glm::glm
  PRIVATE heliograph_subdivide heliograph_image heliograph_shaders OpenImageIO::OpenImageIO fmt::fmt)

# RenderScene as an engine stage (kept apart so the renderer itself does not depend on the engine).
add_library(heliograph_render_stage STATIC render_scene_stage.cpp)
target_include_directories(heliograph_render_stage PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_render_stage PUBLIC heliograph_engine heliograph_render
                      PRIVATE heliograph_image fmt::fmt TBB::tbb)
