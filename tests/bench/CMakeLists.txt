# Benchmarks: built with the project, run by hand (README "Performance"), never asserted in tests.
add_executable(bake_bench bake_bench.cpp)
target_link_libraries(bake_bench PRIVATE heliograph_bake fmt::fmt)
# Only what the bake needs at run time (no OpenImageIO tree): the binary also runs on the GPU machine.
target_link_options(bake_bench PRIVATE -Wl,--as-needed)

# The crate (usdc) reader beside the usda parser on one scene (README "Performance").
add_executable(crate_bench crate_bench.cpp ${CMAKE_SOURCE_DIR}/tests/formats/usd/layer_compare.cpp
                           ${CMAKE_SOURCE_DIR}/tests/formats/usd/usda_writer.cpp)
target_include_directories(crate_bench PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(crate_bench PRIVATE heliograph_usd fmt::fmt)

add_executable(composition_bench composition_bench.cpp)
target_link_libraries(composition_bench PRIVATE heliograph_usd fmt::fmt)
target_compile_definitions(composition_bench PRIVATE HELIOGRAPH_SHARED_DIR="${HELIOGRAPH_SHARED_DIR}")
