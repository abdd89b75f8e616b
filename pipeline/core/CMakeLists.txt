add_library(heliograph_core STATIC error.cpp atomic_file.cpp hash.cpp background_tasks.cpp version.cpp)
target_include_directories(heliograph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_core PUBLIC fmt::fmt TBB::tbb PRIVATE PkgConfig::XXHASH)
# version.h: every output names the version CMake knows, never a literal; on version.cpp alone,
# so that a new version recompiles one file.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS HELIOGRAPH_VERSION="${PROJECT_VERSION}")
