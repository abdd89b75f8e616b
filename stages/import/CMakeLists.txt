add_library(heliograph_import STATIC import_scene.cpp)
target_include_directories(heliograph_import PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_import PUBLIC heliograph_scene heliograph_core nlohmann_json::nlohmann_json
                      PRIVATE heliograph_usd heliograph_gltf heliograph_subdivide)
