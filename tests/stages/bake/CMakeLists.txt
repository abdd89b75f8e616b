heliograph_test(heliograph_bake_tests
  SOURCES bake_passes_test.cpp brdf_lut_test.cpp real_hdr_accuracy_test.cpp light_extraction_test.cpp stiff_cases_test.cpp spherical_harmonics_test.cpp per_texel_rotation_test.cpp negative_exr_test.cpp evaluation_size_test.cpp horizon_accuracy_test.cpp source_plan_test.cpp
  LIBS heliograph_gpu_test_support heliograph_bake heliograph_image OpenEXR::OpenEXR fmt::fmt
  LABELS gpu)
