# The neutral scene model and its binary codec (the Import and Subdivide artifacts).
add_library(heliograph_scene STATIC scene.cpp scene_codec.cpp)
target_include_directories(heliograph_scene PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_scene PUBLIC glm::glm)

add_subdirectory(image)
add_subdirectory(ktx2)
add_subdirectory(usd)
add_subdirectory(gltf)
add_subdirectory(video)
add_subdirectory(colour)
