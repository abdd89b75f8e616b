# OpenImageIO is linked directly too: the tests write .hdr files and crafted inputs with it.
heliograph_test(heliograph_image_tests
  SOURCES pixel_repair_test.cpp latlong_loader_test.cpp latlong_reduce_test.cpp latlong_refusal_test.cpp image_writers_test.cpp
          shared_hdri_test.cpp image_test_files.cpp
  LIBS heliograph_image OpenImageIO::OpenImageIO
  LABELS unit)
