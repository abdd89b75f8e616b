heliograph_test(usd_parser_test SOURCES usd_parser_test.cpp LIBS heliograph_usd LABELS unit)
heliograph_test(usd_composition_test SOURCES usd_composition_test.cpp LIBS heliograph_usd LABELS unit)
heliograph_test(usd_import_test SOURCES usd_import_test.cpp usd_xform_test.cpp LIBS heliograph_usd LABELS unit)
heliograph_test(usd_usdz_test SOURCES usd_usdz_test.cpp LIBS heliograph_usd LABELS unit)
heliograph_test(usd_shared_assets_test SOURCES usd_shared_assets_test.cpp LIBS heliograph_usd LABELS unit)
heliograph_test(usd_crate_test SOURCES usd_crate_test.cpp layer_compare.cpp usda_writer.cpp LIBS heliograph_usd LABELS unit)
target_link_libraries(usd_crate_test PRIVATE PkgConfig::LZ4)
heliograph_test(usd_shading_test SOURCES usd_mtlx_layer_test.cpp usd_mtlx_shading_test.cpp usd_shading_inputs_test.cpp
  LIBS heliograph_usd LABELS unit)
heliograph_test(usd_pcp_museum_test SOURCES usd_pcp_museum_test.cpp pcp_museum.cpp LIBS heliograph_usd LABELS unit)
heliograph_test(usd_composition_arcs_test SOURCES usd_composition_arcs_test.cpp LIBS heliograph_usd LABELS unit)
# Issue 20 item 6: the real binary publishes a glTF scene as USD layers that open and render.
heliograph_test(usd_published_asset_layer_test SOURCES published_asset_layer_test.cpp
  LIBS heliograph_robustness_support heliograph_image nlohmann_json::nlohmann_json LABELS gpu)
target_compile_definitions(usd_published_asset_layer_test PRIVATE HELIOGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
