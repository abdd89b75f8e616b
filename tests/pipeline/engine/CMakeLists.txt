heliograph_test(heliograph_engine_tests
  SOURCES engine_test.cpp write_failure_test.cpp
  LIBS heliograph_engine heliograph_core
  LABELS unit)

heliograph_test(heliograph_turntable_tests
  SOURCES scene_codec_test.cpp
  LIBS heliograph_turntable heliograph_import
  LABELS unit)
target_compile_definitions(heliograph_turntable_tests PRIVATE HELIOGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

heliograph_test(heliograph_turntable_run_tests
  SOURCES turntable_run_test.cpp
  LIBS heliograph_turntable heliograph_core
  LABELS gpu)
