# Benchmarks: built with the project, run by hand (README "Performance"), never asserted in tests.
add_executable(bake_bench bake_bench.cpp)
target_link_libraries(bake_bench PRIVATE heliograph_bake fmt::fmt)
# Only what the bake needs at run time (no OpenImageIO tree): the binary also runs on the GPU machine.
target_link_options(bake_bench PRIVATE -Wl,--as-needed)
