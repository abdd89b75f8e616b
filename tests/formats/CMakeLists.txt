# Tests of formats/: one subdirectory per format library, mirroring the source tree.
add_subdirectory(image)
add_subdirectory(ktx2)
add_subdirectory(gltf)
add_subdirectory(usd)

# The neutral scene model's binary codec (formats/scene_codec.h).
heliograph_test(heliograph_scene_codec_tests
  SOURCES scene_codec_test.cpp
  LIBS heliograph_scene heliograph_import
  LABELS unit)
target_compile_definitions(heliograph_scene_codec_tests PRIVATE HELIOGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_subdirectory(video)
add_subdirectory(colour)
