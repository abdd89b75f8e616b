add_library(heliograph_gltf STATIC gltf_import.cpp accessor.cpp materials.cpp)
target_include_directories(heliograph_gltf PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_gltf PUBLIC heliograph_scene heliograph_core PRIVATE TinyGLTF::TinyGLTF)
