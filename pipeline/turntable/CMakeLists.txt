# The turntable workflow: discovery, configuration, environment resolution, planning and the
# graph wiring of the stage kinds (the engine it runs on knows none of them), and the plan and
# summary text.
add_library(heliograph_turntable STATIC discovery.cpp asset_scan.cpp turntable_config.cpp scene_plan.cpp
            turntable_run.cpp plan_text.cpp)
target_include_directories(heliograph_turntable PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_turntable PUBLIC heliograph_engine heliograph_render_stage heliograph_scene
                      heliograph_environment_stages heliograph_publish
                      PRIVATE heliograph_import_stage heliograph_subdivide_stage heliograph_bake heliograph_usd fmt::fmt)
