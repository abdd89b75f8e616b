# Image files without a GPU: lat-long environment loading (with NaN/Inf repair), reading any
# image as floats, and atomic EXR/PNG writing, all through OpenImageIO. OpenImageIO is linked
# only into the module libheliograph_image.so (image_module.cpp, oiio_*.cpp); heliograph_image,
# which the binary links, loads it on the first image read or written (image_file.h), so a
# process that touches no image never loads OpenImageIO's ~250 shared libraries.
add_library(heliograph_image_module MODULE image_module.cpp oiio_read.cpp oiio_write.cpp)
target_include_directories(heliograph_image_module PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_image_module PRIVATE heliograph_core OpenImageIO::OpenImageIO)
set_target_properties(heliograph_image_module PROPERTIES OUTPUT_NAME heliograph_image
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)

add_library(heliograph_image STATIC
  pixel_repair.cpp
  load_limits.cpp
  orientation.cpp
  image_file.cpp
  image_reader.cpp
  latlong_loader.cpp
  latlong_reduce.cpp
  image_writers.cpp
  text_render.cpp)
target_include_directories(heliograph_image PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_image PUBLIC heliograph_core PRIVATE fmt::fmt)
# Whatever links the loader needs the module built.
add_dependencies(heliograph_image heliograph_image_module)
