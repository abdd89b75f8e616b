add_library(heliograph_usd STATIC
  value.cpp
  material_binding.cpp
  lexer.cpp
  layer.cpp
  parser.cpp
  parser_values.cpp
  parser_types.cpp
  parser_integers.cpp
  parser_checks.cpp
  parser_header.cpp
  shared_bytes.cpp
  usdz.cpp
  crate_codec.cpp
  crate_sections.cpp
  crate_paths.cpp
  crate_arrays.cpp
  crate_values.cpp
  crate_layer.cpp
  layer_assets.cpp
  asset_resolver.cpp
  stage.cpp
  xform.cpp
  gprims.cpp
  attributes.cpp
  shading.cpp
  import.cpp
  inspect.cpp
  mtlx_types.cpp
  mtlx_specs.cpp
  mtlx_layer.cpp
  shading_network.cpp
  shading_signal.cpp
  shading_slots.cpp
  shading_mtlx_graph.cpp
  shading_mtlx_surfaces.cpp
)
target_include_directories(heliograph_usd PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_usd PUBLIC heliograph_scene heliograph_core glm::glm fmt::fmt nlohmann_json::nlohmann_json
                                      PRIVATE PkgConfig::LZ4 Imath::Imath pugixml::pugixml)
