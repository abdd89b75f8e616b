heliograph_test(heliograph_bake_cli_tests
  SOURCES bake_cli_test.cpp
  LIBS heliograph_robustness_support heliograph_ktx2 heliograph_image nlohmann_json::nlohmann_json
  LABELS gpu)

# `heliograph render` through the binary; one BRDF LUT cache (in the build tree) serves every
# test process, so the LUT is baked once per build instead of once per test case.
heliograph_test(heliograph_render_cli_tests
  SOURCES render_cli_test.cpp
  LIBS heliograph_robustness_support heliograph_image OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json fmt::fmt
  LABELS gpu)
target_compile_definitions(heliograph_render_cli_tests PRIVATE
  HELIOGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HELIOGRAPH_RENDER_CLI_CACHE="${CMAKE_CURRENT_BINARY_DIR}/render_cli_cache")

# render and run agree: one set of defaults, one frame naming (issue 22); the command-line
# contract, each reproduction of issue 20 (through the binary; ~2-4 min together on lavapipe).
heliograph_test(heliograph_commands_tests
  SOURCES commands_agree_test.cpp contract_test.cpp
  LIBS heliograph_robustness_support heliograph_engine nlohmann_json::nlohmann_json
  LABELS gpu)
target_compile_definitions(heliograph_commands_tests PRIVATE HELIOGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# --version, --help and plan load no OpenImageIO, FFmpeg or OpenColorIO (< 1 s).
add_test(NAME cli.lazy_modules COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lazy_modules_test.sh $<TARGET_FILE:heliograph>
         ${CMAKE_SOURCE_DIR})
