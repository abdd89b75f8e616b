add_library(heliograph_bake STATIC bake_settings.cpp sky_params.cpp cube_math.cpp sample_tables.cpp baker.cpp baker_bright.cpp baker_irradiance.cpp baker_prefilter.cpp baker_lut_sky.cpp host_cube.cpp bake_products.cpp brdf_reference.cpp light_extraction.cpp reference.cpp error_estimate.cpp spherical_harmonics.cpp)
target_include_directories(heliograph_bake PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_bake PUBLIC heliograph_environment heliograph_gpu heliograph_core glm::glm
                      heliograph_ktx2 heliograph_image nlohmann_json::nlohmann_json
                      PRIVATE Imath::Imath fmt::fmt)
