heliograph_test(heliograph_ktx2_tests
  SOURCES vk_format_test.cpp texel_packing_test.cpp ktx2_roundtrip_test.cpp ktx2_layout_test.cpp dfd_test.cpp
          ktx2_decode_errors_test.cpp ktx2_test_textures.cpp
  LIBS heliograph_ktx2
  LABELS unit)

# The mutation loop links its own copy of the library built with _GLIBCXX_ASSERTIONS: std::span
# and std::vector then check every index, so an out-of-range read aborts the test instead of
# passing unnoticed. The copy takes its sources and settings from heliograph_ktx2 itself.
get_target_property(_ktx2_dir heliograph_ktx2 SOURCE_DIR)
get_target_property(_ktx2_sources heliograph_ktx2 SOURCES)
get_target_property(_ktx2_defs heliograph_ktx2 COMPILE_DEFINITIONS)
get_target_property(_ktx2_libs heliograph_ktx2 LINK_LIBRARIES)
list(TRANSFORM _ktx2_sources PREPEND "${_ktx2_dir}/")
add_library(heliograph_ktx2_checked STATIC EXCLUDE_FROM_ALL ${_ktx2_sources})
target_include_directories(heliograph_ktx2_checked PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(heliograph_ktx2_checked PRIVATE ${_ktx2_defs} PUBLIC _GLIBCXX_ASSERTIONS)
target_link_libraries(heliograph_ktx2_checked PUBLIC ${_ktx2_libs})

heliograph_test(heliograph_ktx2_mutation_tests
  SOURCES ktx2_mutation_test.cpp ktx2_test_textures.cpp
  LIBS heliograph_ktx2_checked
  LABELS unit)
