heliograph_test(heliograph_core_tests
  SOURCES atomic_file_test.cpp error_test.cpp background_tasks_test.cpp module_call_test.cpp
  LIBS heliograph_core
  LABELS unit)
