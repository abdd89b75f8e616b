include(GoogleTest)

# Small helpers every test may use: where shared/ is, a scratch directory, the GPU fixture.
add_library(heliograph_test_support STATIC support/test_paths.cpp support/test_bytes.cpp)
target_include_directories(heliograph_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(heliograph_test_support PRIVATE
  HELIOGRAPH_SHARED_DIR="${HELIOGRAPH_SHARED_DIR}"
  HELIOGRAPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(heliograph_test_support PUBLIC GTest::gtest)

# The shared GPU fixture (a device under the validation layers, a pool, a Baker).
add_library(heliograph_gpu_test_support STATIC support/gpu_fixture.cpp)
target_link_libraries(heliograph_gpu_test_support PUBLIC heliograph_test_support heliograph_bake)

# What `ctest -L unit` runs (the unit and robustness tests) and the binary they run: the
# sanitised tree builds this and the fuzz targets, not the GPU tests it does not run (.ci/run).
add_custom_target(heliograph_unit_tests)
add_dependencies(heliograph_unit_tests heliograph)

# heliograph_test(name SOURCES ... LIBS ... [LABELS ...])
# Every test case is its own ctest entry; Vulkan tests run under the validation layers.
function(heliograph_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} heliograph_test_support GTest::gtest_main)
  if("unit" IN_LIST T_LABELS)
    add_dependencies(heliograph_unit_tests ${name})
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600
               ENVIRONMENT "XDG_RUNTIME_DIR=/tmp;HELIOGRAPH_VALIDATION=1;OCIO=")
endfunction()

add_subdirectory(pipeline)
add_subdirectory(formats)
add_subdirectory(stages)
add_subdirectory(shaders)
add_subdirectory(robustness)
add_subdirectory(layering)
add_subdirectory(storm)
if(HELIOGRAPH_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(examples)
add_subdirectory(slurm)
add_subdirectory(bench)
