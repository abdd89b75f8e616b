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
heliograph_test(heliograph_asset_root_tests SOURCES asset_root_test.cpp asset_root_commands_test.cpp
  LIBS heliograph_robustness_support LABELS unit)
heliograph_test(heliograph_bad_gltf_tests SOURCES bad_gltf_test.cpp
  LIBS heliograph_robustness_support LABELS unit)
heliograph_test(heliograph_bad_crate_tests SOURCES bad_crate_test.cpp crate_surgery.cpp
  LIBS heliograph_robustness_support PkgConfig::LZ4 LABELS unit)

# The fuzz targets as plain functions, replayed over tests/fuzz/regressions/<target>/.
set(_fuzz ${CMAKE_SOURCE_DIR}/tests/fuzz)
heliograph_test(heliograph_fuzz_regression_tests
  SOURCES fuzz_regression_test.cpp ${_fuzz}/fuzz_support.cpp ${_fuzz}/fuzz_stage.cpp ${_fuzz}/fuzz_usda.cpp ${_fuzz}/fuzz_compose.cpp ${_fuzz}/fuzz_usdz.cpp
          ${_fuzz}/fuzz_usdc.cpp ${CMAKE_SOURCE_DIR}/tests/formats/usd/layer_compare.cpp
          ${_fuzz}/fuzz_gltf.cpp ${_fuzz}/fuzz_latlong.cpp ${_fuzz}/fuzz_ktx2.cpp ${_fuzz}/fuzz_ktx2_roundtrip.cpp ${_fuzz}/fuzz_mtlx.cpp
          bad_files.cpp
  LIBS heliograph_usd heliograph_gltf heliograph_image heliograph_ktx2 heliograph_subdivide heliograph_core
       OpenImageIO::OpenImageIO
  LABELS unit)
target_compile_definitions(heliograph_fuzz_regression_tests PRIVATE
  HELIOGRAPH_FUZZ_REGRESSIONS_DIR="${_fuzz}/regressions")

# kill -9 of `run` at 4 seeded random moments, each followed by verify, a run and a byte
# comparison with a clean run (faults/kill_at_random_test.sh; its long mode kills 50 times). The
# disk-full, read-only cache and shared-OUT faults are faults/faults_test.sh, run by hand: CI has
# no time left for them (README, "Robustness").
add_test(NAME robustness.kill_at_random
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults/kill_at_random_test.sh $<TARGET_FILE:heliograph> ${CMAKE_SOURCE_DIR} 4 21)
set_tests_properties(robustness.kill_at_random PROPERTIES LABELS "gpu;slow" TIMEOUT 900 ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
