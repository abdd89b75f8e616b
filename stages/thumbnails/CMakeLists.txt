# Asset thumbnails and cards (usd-wg/assets' layout) and the layer that points USD tools at them.
add_library(heliograph_thumbnails STATIC card_views.cpp thumbnail_render.cpp)
target_include_directories(heliograph_thumbnails PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_thumbnails PUBLIC heliograph_render heliograph_scene glm::glm PRIVATE fmt::fmt)
