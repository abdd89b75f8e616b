# The video library through the loader the binary uses (the module is dlopen'ed), decoded back
# with libavformat; the palette is tested on its own.
heliograph_test(heliograph_video_tests
  SOURCES video_encode_test.cpp gif_palette_test.cpp
  LIBS heliograph_video heliograph_video_codec
  LABELS unit)
