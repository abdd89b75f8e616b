# The review page in headless chromium (DevTools protocol over a pipe); the screenshot is kept in
# this directory of the build (review_page.png).
heliograph_test(heliograph_review_page_tests
  SOURCES review_page_test.cpp ../../support/headless_browser.cpp
  LIBS heliograph_robustness_support heliograph_video nlohmann_json::nlohmann_json fmt::fmt
  LABELS gpu slow)
target_compile_definitions(heliograph_review_page_tests PRIVATE
  HELIOGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" HELIOGRAPH_TEST_ARTIFACTS="${CMAKE_CURRENT_BINARY_DIR}"
  HELIOGRAPH_DELIVERY_CACHE="${CMAKE_CURRENT_BINARY_DIR}/delivery_cache")
