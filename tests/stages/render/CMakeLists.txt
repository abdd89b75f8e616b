heliograph_test(heliograph_render_tests
  SOURCES render_test.cpp light_units_test.cpp visibility_test.cpp backface_clusters_test.cpp energy_compensation_test.cpp masked_shadow_test.cpp area_light_test.cpp display_encode_test.cpp shadow_casters_test.cpp degenerate_scenes_test.cpp test_scenes.cpp
  LIBS heliograph_gpu_test_support heliograph_render heliograph_bake heliograph_image heliograph_import
  LABELS gpu)

# Not a test: times the issue's 36-frame 1024^2 turntable of a subdivided torus (benchmarks
# measure, tests assert behaviour).
add_executable(render_bench render_bench.cpp test_scenes.cpp)
target_link_libraries(render_bench PRIVATE heliograph_render heliograph_bake heliograph_image fmt::fmt)

# Issue 22 item 2: no NaN and no isolated dark pixel on the shared glTF models and USD scenes.
heliograph_test(heliograph_dark_speck_tests
  SOURCES dark_speck_test.cpp
  LIBS heliograph_gpu_test_support heliograph_render heliograph_bake heliograph_image heliograph_gltf heliograph_usd fmt::fmt
  LABELS gpu)
