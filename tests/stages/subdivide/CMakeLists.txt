heliograph_test(subdivide_refine_test
  SOURCES refine_test.cpp
  LIBS heliograph_subdivide
  LABELS unit)

# Not a test: times a large refinement (tests assert behaviour, benchmarks measure).
add_executable(subdivide_bench refine_bench.cpp)
target_link_libraries(subdivide_bench PRIVATE heliograph_subdivide)

heliograph_test(subdivide_tangents_test
  SOURCES tangents_test.cpp
  LIBS heliograph_subdivide heliograph_gltf
  LABELS unit)
