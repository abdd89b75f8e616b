# End-to-end checks of examples/ through the heliograph binary.
add_test(NAME examples.showroom
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/showroom_test.sh $<TARGET_FILE:make_showroom> $<TARGET_FILE:heliograph>
                 ${CMAKE_SOURCE_DIR})
add_test(NAME examples.cache_safety
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cache_safety_test.sh $<TARGET_FILE:heliograph> ${CMAKE_SOURCE_DIR})
set_tests_properties(examples.showroom examples.cache_safety PROPERTIES LABELS "gpu;slow" TIMEOUT 900
                     ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
