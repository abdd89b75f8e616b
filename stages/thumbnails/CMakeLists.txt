# Asset thumbnails and cards (usd-wg/assets' layout) and the layer that points USD tools at them.
# heliograph_card_views (where each picture is seen from, and the layer) needs no GPU: Publish
# writes the layer with it. heliograph_thumbnails renders the pictures; heliograph_thumbnails_stage
# is its engine adapter.
add_library(heliograph_card_views STATIC card_views.cpp)
target_include_directories(heliograph_card_views PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_card_views PUBLIC heliograph_scene glm::glm PRIVATE fmt::fmt)

add_library(heliograph_thumbnails STATIC thumbnail_render.cpp)
target_include_directories(heliograph_thumbnails PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_thumbnails PUBLIC heliograph_card_views heliograph_render heliograph_scene)

add_library(heliograph_thumbnails_stage STATIC thumbnail_stage.cpp)
target_include_directories(heliograph_thumbnails_stage PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_thumbnails_stage PUBLIC heliograph_engine heliograph_render_stage heliograph_colour
                      PRIVATE heliograph_thumbnails heliograph_card_views heliograph_image)
