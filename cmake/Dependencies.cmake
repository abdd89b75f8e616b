# Every dependency comes from a Debian 12 package (README lists them). Two Debian packaging quirks
# are worked around here; see the comments.
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_program(SPIRV_VAL spirv-val REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian's OIIO target lists /usr/include/opencv4, which exists only with libopencv-core-dev.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(REMOVE_ITEM _oiio_inc /usr/include/opencv4)
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")
find_package(OpenEXR CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
# Debian's OpenSubdivConfig.cmake names libosdCPU.a / libosdGPU.a, which are not shipped.
find_path(OSD_INCLUDE_DIR opensubdiv/version.h REQUIRED)
find_library(OSD_CPU_LIB osdCPU REQUIRED)
if(NOT TARGET OpenSubdiv::osdCPU)
  add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES IMPORTED_LOCATION ${OSD_CPU_LIB}
                        INTERFACE_INCLUDE_DIRECTORIES ${OSD_INCLUDE_DIR})
endif()
find_package(TinyGLTF CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
