# KTX 2.0 container: writer and defensive reader for the uncompressed formats the bake produces.
# No GPU and no libktx: written from the Khronos specification so the reader can be fuzzed and
# trusted on its own terms.
add_library(heliograph_ktx2 STATIC
  vk_format.cpp
  dfd.cpp
  ktx2_writer.cpp
  ktx2_reader.cpp
  texel_packing.cpp)
target_include_directories(heliograph_ktx2 PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(heliograph_ktx2 PRIVATE HELIOGRAPH_VERSION="${PROJECT_VERSION}")
target_link_libraries(heliograph_ktx2 PUBLIC heliograph_core PRIVATE Imath::Imath fmt::fmt)
