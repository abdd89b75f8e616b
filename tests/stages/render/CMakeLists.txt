heliograph_test(heliograph_render_tests
  SOURCES render_test.cpp test_scenes.cpp
  LIBS heliograph_gpu_test_support heliograph_render heliograph_bake heliograph_image
  LABELS gpu)
