# OpenColorIO through the loader (the module is dlopen'ed, as in the binary); fp64 references.
heliograph_test(heliograph_colour_tests
  SOURCES colour_config_test.cpp
  LIBS heliograph_colour glm::glm
  LABELS unit)

# Declared texture colour spaces to the rendered pixel (GPU, lavapipe).
heliograph_test(heliograph_colour_render_tests
  SOURCES colour_render_test.cpp
  LIBS heliograph_colour heliograph_gpu_test_support heliograph_render heliograph_import heliograph_image fmt::fmt
  LABELS gpu)
