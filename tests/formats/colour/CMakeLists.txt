# OpenColorIO through the loader (the module is dlopen'ed, as in the binary); fp64 references.
heliograph_test(heliograph_colour_tests
  SOURCES colour_config_test.cpp
  LIBS heliograph_colour glm::glm
  LABELS unit)

