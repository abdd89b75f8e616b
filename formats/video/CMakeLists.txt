# Turntable videos (no GPU). heliograph_video_codec holds the FFmpeg code and is linked only into
# the module libheliograph_video.so (and the tests that test it directly); the binary links
# heliograph_video, which loads the module with dlopen on the first video (video_loader.h).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)

add_library(heliograph_video_codec STATIC av_encode.cpp av_decode.cpp gif_palette.cpp video.cpp)
target_include_directories(heliograph_video_codec PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_video_codec PUBLIC PkgConfig::FFMPEG PRIVATE fmt::fmt)

add_library(heliograph_video_module MODULE video_module.cpp)
target_link_libraries(heliograph_video_module PRIVATE heliograph_video_codec fmt::fmt)
set_target_properties(heliograph_video_module PROPERTIES OUTPUT_NAME heliograph_video
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)

add_library(heliograph_video STATIC video.cpp video_loader.cpp)
target_include_directories(heliograph_video PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heliograph_video PUBLIC heliograph_core)
# Whatever links the loader needs the module built.
add_dependencies(heliograph_video heliograph_video_module)
