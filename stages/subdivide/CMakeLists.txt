add_library(heliograph_subdivide STATIC refine.cpp osd_tags.cpp cage.cpp triangulate.cpp tangents.cpp)
target_include_directories(heliograph_subdivide PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_subdivide PUBLIC heliograph_scene heliograph_core
                      PRIVATE OpenSubdiv::osdCPU TBB::tbb)
