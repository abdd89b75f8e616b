add_executable(heliograph main.cpp gpu_options.cpp scene_options.cpp cmd_bake.cpp cmd_doctor.cpp cmd_inspect.cpp cmd_report.cpp cmd_render.cpp cmd_run.cpp cmd_plan.cpp cmd_cache.cpp cmd_submit.cpp)
target_link_libraries(heliograph PRIVATE heliograph_report heliograph_turntable heliograph_render heliograph_bake heliograph_import heliograph_usd heliograph_subdivide heliograph_image heliograph_gpu heliograph_core CLI11::CLI11
                      fmt::fmt nlohmann_json::nlohmann_json)
# build/heliograph: the path README's commands use.
set_target_properties(heliograph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# `cmake --install build --prefix P`: P/bin/heliograph and the modules in P/lib/heliograph, where
# the binary looks for them (pipeline/core/module_loader.h).
install(TARGETS heliograph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS heliograph_image_module heliograph_colour_module heliograph_video_module
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/heliograph)
