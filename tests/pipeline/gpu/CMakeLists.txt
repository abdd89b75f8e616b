heliograph_test(heliograph_gpu_tests
  SOURCES texture_pool_test.cpp device_test.cpp
  LIBS heliograph_gpu_test_support heliograph_gpu
  LABELS gpu)
