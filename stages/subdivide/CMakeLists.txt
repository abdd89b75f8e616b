add_library(heliograph_subdivide STATIC refine.cpp osd_tags.cpp cage.cpp triangulate.cpp tangents.cpp)
target_include_directories(heliograph_subdivide PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_subdivide PUBLIC heliograph_scene heliograph_core
                      PRIVATE OpenSubdiv::osdCPU TBB::tbb)

# Subdivide as an engine stage.
add_library(heliograph_subdivide_stage STATIC subdivide_stage.cpp)
target_include_directories(heliograph_subdivide_stage PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_subdivide_stage PUBLIC heliograph_engine heliograph_scene
                      PRIVATE heliograph_subdivide fmt::fmt)
