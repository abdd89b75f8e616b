heliograph_test(heliograph_bake_cli_tests
  SOURCES bake_cli_test.cpp
  LIBS heliograph_robustness_support heliograph_ktx2 heliograph_image nlohmann_json::nlohmann_json
  LABELS gpu)
