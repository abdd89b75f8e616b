# RenderScene: PBR turntables on Vulkan (dynamic rendering, MSAA, shadow map, split-sum IBL).
# turntable.h is the public entry; the other files are one concern each (see its header).
add_library(heliograph_render STATIC
  turntable.cpp
  render_device.cpp
  scene_upload.cpp
  draw_list.cpp
  material_sets.cpp
  shadow_pass.cpp
  main_pass.cpp
  visibility_pass.cpp
  frame_targets.cpp
  frame_loop.cpp
  render_plan.cpp
  frame_data.cpp
  gpu_scene.cpp
  texture_decode.cpp
  pipelines.cpp
  shadow_casters.cpp
  attachments.cpp
  view_setup.cpp
  tonemap.cpp
  backface_clusters.cpp)
target_include_directories(heliograph_render PUBLIC ${CMAKE_SOURCE_DIR})
# Vulkan create-infos and push constants are filled by designated initialisers, which leave the
# fields they do not name value-initialised on purpose; GCC 12 still warns about those.
target_compile_options(heliograph_render PRIVATE -Wno-missing-field-initializers)
target_link_libraries(heliograph_render
  PUBLIC heliograph_environment heliograph_gpu heliograph_scene heliograph_core glm::glm
  PRIVATE heliograph_subdivide heliograph_image heliograph_shaders fmt::fmt)

# RenderScene as an engine stage (kept apart so the renderer itself does not depend on the engine).
add_library(heliograph_render_stage STATIC render_scene_stage.cpp)
target_include_directories(heliograph_render_stage PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_render_stage PUBLIC heliograph_engine heliograph_render heliograph_colour
                      PRIVATE heliograph_image fmt::fmt TBB::tbb)
