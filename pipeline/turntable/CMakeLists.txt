# The turntable workflow: discovery, configuration, environment resolution, planning and the
# graph wiring of the stage kinds (the engine it runs on knows none of them), and the plan and
# summary text.
add_library(heliograph_turntable STATIC discovery.cpp asset_scan.cpp turntable_config.cpp config_json.cpp scene_plan.cpp scene_graph.cpp
            turntable_run.cpp plan_text.cpp environment_bake.cpp scene_render.cpp
            farm_plan.cpp slurm_scripts.cpp slurm_submit.cpp)
target_include_directories(heliograph_turntable PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_turntable PUBLIC heliograph_engine heliograph_render_stage heliograph_scene
                      heliograph_environment_stages heliograph_publish
                      heliograph_import_stage heliograph_colour heliograph_video
                      PRIVATE heliograph_subdivide heliograph_bake heliograph_usd heliograph_video_stage
                              heliograph_thumbnails_stage fmt::fmt)
