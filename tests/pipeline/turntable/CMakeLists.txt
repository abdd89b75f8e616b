heliograph_test(heliograph_turntable_run_tests
  SOURCES turntable_run_test.cpp
  LIBS heliograph_turntable heliograph_core
  LABELS gpu)
