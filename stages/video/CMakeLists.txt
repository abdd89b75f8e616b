# EncodeVideo: the turntable's frames as one video artifact (FFmpeg through the video module).
add_library(heliograph_video_stage STATIC video_stage.cpp)
target_include_directories(heliograph_video_stage PUBLIC ${CMAKE_SOURCE_DIR})
pkg_check_modules(FFMPEG_HEADERS REQUIRED libavcodec libavformat libswscale)
target_include_directories(heliograph_video_stage PRIVATE ${FFMPEG_HEADERS_INCLUDE_DIRS})
target_link_libraries(heliograph_video_stage PUBLIC heliograph_engine heliograph_video
                      PRIVATE heliograph_image heliograph_core fmt::fmt)
