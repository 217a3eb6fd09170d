# mocast_app_core: the CLI commands that need no LibTorch; the `mocast` executable. Model commands
# reach LibTorch through the mocast_model plugin, loaded at run time only when a command needs it.
find_package(nlohmann_json 3 REQUIRED)
find_package(GIF REQUIRED)  # Debian's giflib (libgif-dev)

add_library(mocast_app_core STATIC
  cli.cpp
  clip_options.cpp
  cmd_info.cpp
  cmd_checkpoints.cpp
  cmd_eval.cpp
  cmd_export.cpp
  cmd_positions.cpp
  cmd_predict.cpp
  cmd_render.cpp
  cmd_train.cpp
  cmd_view.cpp
  demo.cpp
  export_frames.cpp
  export_job.cpp
  export_runner.cpp
  flat_fills.cpp
  frame_range.cpp
  gif_writer.cpp
  gltf_writer.cpp
  joint_maps.cpp
  model_plugin.cpp
  offscreen_frames.cpp
  palette.cpp
  predictors.cpp
  resources.cpp
  scene_builder.cpp
  session.cpp
  session_mapped.cpp
  plot_texture.cpp
  plot_widgets.cpp
  view_options.cpp
  viewer.cpp
  viewer_commands.cpp
  viewer_export.cpp
  viewer_panels.cpp
  viewer_script.cpp
  viewer_settings.cpp
)
target_include_directories(mocast_app_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(mocast_app_core PUBLIC mocast_motion mocast_model_core mocast_render nlohmann_json::nlohmann_json GIF::GIF ${CMAKE_DL_LIBS})

add_executable(mocast main.cpp)
target_link_libraries(mocast PRIVATE mocast_app_core)
set_target_properties(mocast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
