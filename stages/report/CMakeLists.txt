add_library(heliograph_report STATIC plot.cpp bake_report.cpp preset_comparison.cpp sphere_reference.cpp render_report.cpp)
target_include_directories(heliograph_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_report PUBLIC heliograph_bake heliograph_render nlohmann_json::nlohmann_json
                      PRIVATE heliograph_image heliograph_core fmt::fmt TBB::tbb)
