heliograph_test(heliograph_turntable_run_tests
  SOURCES turntable_run_test.cpp
  LIBS heliograph_turntable heliograph_core
  LABELS gpu)

# One field list per serialised type: every member listed (unit; no GPU).
heliograph_test(heliograph_field_lists_tests
  SOURCES field_lists_test.cpp
  LIBS heliograph_import_stage heliograph_publish heliograph_render heliograph_bake heliograph_engine
  LABELS unit)
heliograph_test(heliograph_discovery_tests
  SOURCES discovery_test.cpp
  LIBS heliograph_turntable heliograph_core
  LABELS unit)
