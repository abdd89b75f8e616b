add_library(heliograph_import STATIC import_scene.cpp)
target_include_directories(heliograph_import PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_import PUBLIC heliograph_scene heliograph_core nlohmann_json::nlohmann_json
                      PRIVATE heliograph_usd heliograph_gltf heliograph_subdivide)

# Import as an engine stage (its summary is the facts the planner decides with).
add_library(heliograph_import_stage STATIC import_stage.cpp scene_facts.cpp)
target_include_directories(heliograph_import_stage PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_import_stage PUBLIC heliograph_engine heliograph_scene
                      PRIVATE heliograph_import heliograph_render)
