heliograph_test(heliograph_thumbnails_tests
  SOURCES card_views_test.cpp
  LIBS heliograph_card_views heliograph_usd glm::glm
  LABELS unit)
