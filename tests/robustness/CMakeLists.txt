# Robustness: the real `heliograph` binary on bad inputs (issue 7), and the fuzzers' regression
# inputs replayed through the same entry points the fuzzers use (tests/fuzz).
add_library(heliograph_robustness_support STATIC cli_runner.cpp refusal.cpp bad_files.cpp)
target_link_libraries(heliograph_robustness_support PUBLIC heliograph_test_support heliograph_image)
target_compile_definitions(heliograph_robustness_support PRIVATE HELIOGRAPH_BINARY="$<TARGET_FILE:heliograph>")
add_dependencies(heliograph_robustness_support heliograph)

heliograph_test(heliograph_bad_image_tests SOURCES bad_images_test.cpp
  LIBS heliograph_robustness_support LABELS unit)
heliograph_test(heliograph_bad_usd_tests SOURCES bad_usd_test.cpp
  LIBS heliograph_robustness_support LABELS unit)
heliograph_test(heliograph_asset_root_tests SOURCES asset_root_test.cpp
  LIBS heliograph_robustness_support LABELS unit)
heliograph_test(heliograph_bad_gltf_tests SOURCES bad_gltf_test.cpp
  LIBS heliograph_robustness_support LABELS unit)
