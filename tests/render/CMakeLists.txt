# Renderer tests: golden images through OSMesa (no X) and the real viewer window under Xvfb,
# driven by the scripts in tests/gui. Every GL test runs pinned to GL 3.3 core.
set(MOCAST_GL_ENV ${MOCAST_TEST_ENV} "MESA_GL_VERSION_OVERRIDE=3.3FC" "MESA_GLSL_VERSION_OVERRIDE=330")

find_package(GIF REQUIRED)  # test_gui_export decodes the viewer's GIF with giflib

add_executable(test_render test_golden.cpp test_renderer.cpp test_gui.cpp test_gui_export.cpp
               test_plot_texture.cpp)
target_link_libraries(test_render PRIVATE mocast_viewer GIF::GIF GTest::gtest_main)
mocast_test_target(test_render)
mocast_discover_tests(test_render PREFIX "render." TIMEOUT 600 ENV ${MOCAST_GL_ENV})

# The viewer picking a model for a clip given alone: the window under Xvfb, and the picker in
# process through the model plugin. Its own test so that it can run alone: ctest -R gui_pick.
mocast_plugin_test(render_gui_pick test_gui_pick.cpp LINK mocast_viewer TIMEOUT 600
                   ENV ${MOCAST_GL_ENV})
