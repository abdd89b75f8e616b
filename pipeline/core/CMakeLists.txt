add_library(heliograph_core STATIC error.cpp atomic_file.cpp hash.cpp)
target_include_directories(heliograph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_core PUBLIC fmt::fmt PRIVATE PkgConfig::XXHASH)
