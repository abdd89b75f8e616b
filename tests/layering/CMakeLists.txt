# The include rule between layers (seconds; no build product needed).
add_test(NAME layering.includes_point_down
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${CMAKE_SOURCE_DIR})
add_test(NAME layering.check_can_fail
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_selftest.sh ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh)
# PROJECT_VERSION is written by CMake alone (pipeline/core/version.h): no source spells it.
add_test(NAME layering.version_from_cmake
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_version_literal.sh ${CMAKE_SOURCE_DIR} ${PROJECT_VERSION})
set_tests_properties(layering.includes_point_down layering.check_can_fail layering.version_from_cmake
                     PROPERTIES LABELS unit)
