heliograph_test(heliograph_report_tests
  SOURCES preset_comparison_test.cpp sphere_reference_test.cpp
  LIBS heliograph_gpu_test_support heliograph_report heliograph_bake heliograph_image
  LABELS gpu)
