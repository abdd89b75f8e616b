# Colour management (no GPU). heliograph_colour_ocio holds the OpenColorIO code and is linked
# only into the module libheliograph_colour.so (and its tests); heliograph_colour, which the
# binary links, decides what needs no OpenColorIO and loads the module for the rest.
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)

add_library(heliograph_colour_ocio STATIC builtin_config.cpp colour_space.cpp)
target_include_directories(heliograph_colour_ocio PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_colour_ocio PUBLIC PkgConfig::OCIO)

add_library(heliograph_colour_module MODULE colour_module.cpp)
target_link_libraries(heliograph_colour_module PRIVATE heliograph_colour_ocio)
set_target_properties(heliograph_colour_module PROPERTIES OUTPUT_NAME heliograph_colour
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)

add_library(heliograph_colour STATIC colour_space.cpp colour_loader.cpp display_transform.cpp texture_spaces.cpp)
target_include_directories(heliograph_colour PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_colour PUBLIC heliograph_core heliograph_scene heliograph_image PRIVATE fmt::fmt)
add_dependencies(heliograph_colour heliograph_colour_module)
