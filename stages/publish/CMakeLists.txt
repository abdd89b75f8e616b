# Publish: the per-scene output directory (frames, contact sheet, turntable.usda, lighting.usda)
# and the once-per-run report.json / index.html.
add_library(heliograph_publish STATIC layers.cpp publish_stage.cpp run_report.cpp review_page.cpp environment_thumbnail.cpp
            output_dir.cpp asset_layer.cpp)
target_include_directories(heliograph_publish PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_publish PUBLIC heliograph_engine glm::glm nlohmann_json::nlohmann_json
                      PRIVATE heliograph_environment_stages heliograph_thumbnails_stage heliograph_core heliograph_image heliograph_render heliograph_usd heliograph_scene
                              fmt::fmt)
