heliograph_test(heliograph_environment_stage_tests
  SOURCES brdf_lut_stage_test.cpp
  LIBS heliograph_environment_stages heliograph_engine
  LABELS gpu)
