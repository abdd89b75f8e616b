heliograph_test(gltf_import_test
  SOURCES gltf_import_test.cpp
  LIBS heliograph_gltf heliograph_subdivide
  LABELS unit)
