add_library(heliograph_core STATIC error.cpp atomic_file.cpp hash.cpp background_tasks.cpp version.cpp module_loader.cpp
            module_call.cpp edit_distance.cpp)
target_include_directories(heliograph_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_core PUBLIC fmt::fmt TBB::tbb ${CMAKE_DL_LIBS} PRIVATE PkgConfig::XXHASH)
# version.h: every output names the version CMake knows, never a literal; on version.cpp alone,
# so that a new version recompiles one file.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS HELIOGRAPH_VERSION="${PROJECT_VERSION}")
# Where modules (libheliograph_*.so) are looked for when they are not beside the executable:
# test executables live in subdirectories of the build.
# An installed heliograph finds them in HELIOGRAPH_INSTALLED_MODULE_DIR relative to its bin/ (see
# the install rules in pipeline/cli).
set_source_files_properties(module_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "HELIOGRAPH_MODULE_DIR=\"${CMAKE_BINARY_DIR}\";HELIOGRAPH_INSTALLED_MODULE_DIR=\"${HELIOGRAPH_INSTALLED_MODULE_DIR}\"")
