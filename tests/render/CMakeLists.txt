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
add_executable(test_gui_pick test_gui_pick.cpp)
target_link_libraries(test_gui_pick PRIVATE mocast_viewer GTest::gtest_main)
mocast_test_target(test_gui_pick)
add_dependencies(test_gui_pick mocast)
if(MOCAST_WITH_TORCH)
  add_dependencies(test_gui_pick mocast_model)
  add_test(NAME render_gui_pick COMMAND test_gui_pick)
  set_tests_properties(render_gui_pick PROPERTIES ENVIRONMENT "${MOCAST_GL_ENV}" TIMEOUT 600)
endif()
