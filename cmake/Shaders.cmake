# GLSL under shaders/ is compiled to SPIR-V at build time with glslangValidator and embedded in
# the binary (heliograph_shaders library), so an installed heliograph needs no shader files.
#   heliograph_add_shaders(TARGET name ROOT dir SOURCES a.comp b.frag ...)
# Registry names are paths relative to ROOT ("bake/irradiance.comp").
function(heliograph_add_shaders)
  cmake_parse_arguments(S "" "TARGET;ROOT" "SOURCES" ${ARGN})
  set(spv_files)
  set(names)
  foreach(src ${S_SOURCES})
    file(RELATIVE_PATH rel ${S_ROOT} ${src})
    set(spv ${CMAKE_BINARY_DIR}/spirv/${rel}.spv)
    get_filename_component(spv_dir ${spv} DIRECTORY)
    add_custom_command(
      OUTPUT ${spv}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${spv_dir}
      COMMAND Vulkan::glslangValidator --target-env vulkan1.2 -I${S_ROOT}/common
              --depfile ${spv}.d -o ${spv} ${src}
      DEPENDS ${src}
      DEPFILE ${spv}.d
      COMMENT "glslang ${rel}"
      VERBATIM)
    list(APPEND spv_files ${spv})
    list(APPEND names ${rel})
  endforeach()
  set(embedded ${CMAKE_BINARY_DIR}/spirv/shaders_embedded.cpp)
  add_custom_command(
    OUTPUT ${embedded}
    COMMAND ${CMAKE_COMMAND} "-DNAMES=${names}" "-DFILES=${spv_files}" -DOUT=${embedded}
            -P ${CMAKE_SOURCE_DIR}/cmake/EmbedSpirv.cmake
    DEPENDS ${spv_files} ${CMAKE_SOURCE_DIR}/cmake/EmbedSpirv.cmake
    COMMENT "embed SPIR-V"
    VERBATIM)
  add_library(${S_TARGET} STATIC ${embedded} ${S_ROOT}/registry.cpp)
  target_include_directories(${S_TARGET} PUBLIC ${CMAKE_SOURCE_DIR})
  set(HELIOGRAPH_SPIRV_FILES ${spv_files} PARENT_SCOPE)
endfunction()
