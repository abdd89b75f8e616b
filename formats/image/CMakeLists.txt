# Image files without a GPU: lat-long environment loading (with NaN/Inf repair) and atomic
# EXR/PNG writing, all through OpenImageIO. OpenImageIO stays out of the public headers.
add_library(heliograph_image STATIC
  pixel_repair.cpp
  load_limits.cpp
  orientation.cpp
  oiio_read.cpp
  image_reader.cpp
  latlong_loader.cpp
  image_writers.cpp)
target_include_directories(heliograph_image PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_image
  PUBLIC heliograph_core
  PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR Imath::Imath fmt::fmt)
