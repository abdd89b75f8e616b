heliograph_test(heliograph_engine_tests
  SOURCES engine_test.cpp write_failure_test.cpp progress_test.cpp
  LIBS heliograph_engine heliograph_core
  LABELS unit)
