heliograph_test(heliograph_bake_tests
  SOURCES reference.cpp bake_passes_test.cpp
  LIBS heliograph_gpu_test_support heliograph_bake
  LABELS gpu)
