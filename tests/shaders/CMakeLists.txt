# Every SPIR-V module the build embeds passes spirv-val for the Vulkan environment it targets.
foreach(spv ${HELIOGRAPH_SPIRV_FILES})
  file(RELATIVE_PATH rel ${CMAKE_BINARY_DIR}/spirv ${spv})
  add_test(NAME "spirv-val:${rel}" COMMAND ${SPIRV_VAL} --target-env vulkan1.2 ${spv})
  set_tests_properties("spirv-val:${rel}" PROPERTIES LABELS unit)
endforeach()
