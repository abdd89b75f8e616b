# Agreement with Storm (OpenUSD's renderer) on OpenUSD's imaging test scenes in shared/: the real
# binary renders each scene as the OpenUSD test harness does and the frame is compared with the
# baseline image. Skips when shared/assets is absent.
heliograph_test(heliograph_storm_agreement_tests
  SOURCES storm_agreement_test.cpp uniform_dome_test.cpp storm_cases.cpp storm_harness.cpp image_compare.cpp
  LIBS heliograph_robustness_support heliograph_usd heliograph_image fmt::fmt
  LABELS gpu)
