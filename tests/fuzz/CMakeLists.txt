# libFuzzer targets (clang only; configure with the "fuzz" preset). Each links the library it
# fuzzes, built with -fsanitize=fuzzer-no-link,address,undefined by the preset, and its corpus is
# seeded at run time by run_fuzzers.sh. The same sources are replayed over regressions/ by the
# ordinary test heliograph_fuzz_regression_tests (tests/robustness).
if(NOT HELIOGRAPH_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HELIOGRAPH_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

set(HELIOGRAPH_FUZZ_TARGETS usda compose usdz usdc gltf latlong ktx2 ktx2_roundtrip mtlx)
set(_libs_usda heliograph_usd heliograph_subdivide)
set(_libs_compose heliograph_usd heliograph_subdivide)
set(_libs_usdz heliograph_usd heliograph_subdivide)
set(_libs_usdc heliograph_usd heliograph_subdivide)
set(_srcs_usdc $<TARGET_OBJECTS:fuzz_stage_objects> ${CMAKE_SOURCE_DIR}/tests/formats/usd/layer_compare.cpp)
foreach(t usda compose usdz mtlx)
  set(_srcs_${t} $<TARGET_OBJECTS:fuzz_stage_objects>)
endforeach()
set(_libs_gltf heliograph_gltf heliograph_subdivide)
set(_libs_latlong heliograph_image OpenImageIO::OpenImageIO)
set(_libs_ktx2 heliograph_ktx2)
set(_libs_ktx2_roundtrip heliograph_ktx2)
set(_libs_mtlx heliograph_usd heliograph_subdivide)

# What several targets share is compiled once (CI builds every fuzz object from scratch).
add_library(fuzz_support_objects OBJECT fuzz_support.cpp)
add_library(fuzz_stage_objects OBJECT fuzz_stage.cpp)
target_include_directories(fuzz_support_objects PRIVATE ${CMAKE_SOURCE_DIR})
target_include_directories(fuzz_stage_objects PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(fuzz_support_objects PRIVATE heliograph_subdivide heliograph_scene)
target_link_libraries(fuzz_stage_objects PRIVATE heliograph_usd)

foreach(t IN LISTS HELIOGRAPH_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cpp $<TARGET_OBJECTS:fuzz_support_objects> ${_srcs_${t}})
  target_include_directories(fuzz_${t} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(fuzz_${t} PRIVATE HELIOGRAPH_LIBFUZZER)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${t} PRIVATE ${_libs_${t}} heliograph_subdivide heliograph_core)
endforeach()
add_custom_target(heliograph_fuzzers)
foreach(t IN LISTS HELIOGRAPH_FUZZ_TARGETS)
  add_dependencies(heliograph_fuzzers fuzz_${t})
endforeach()

# Writes the generated part of the seed corpora (run_fuzzers.sh runs it).
add_executable(fuzz_make_seeds make_seeds.cpp ${CMAKE_SOURCE_DIR}/tests/robustness/bad_files.cpp
                               ${CMAKE_SOURCE_DIR}/tests/support/test_bytes.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(fuzz_make_seeds PRIVATE heliograph_ktx2 heliograph_image heliograph_core)
add_dependencies(heliograph_fuzzers fuzz_make_seeds)
