# mocast_cli: the command table and one file per command (CLI11); the `mocast` executable. Model
# commands reach LibTorch through the plugin, loaded only when a command needs it.
add_library(mocast_cli STATIC
  pick_options.cpp
  clip_options.cpp
  cmd_checkpoints.cpp
  cmd_eval.cpp
  cmd_export.cpp
  cmd_info.cpp
  cmd_positions.cpp
  cmd_predict.cpp
  cmd_render.cpp
  cmd_train.cpp
  cmd_view.cpp
  command_table.cpp
  eval_clips.cpp
  frame_range.cpp
  positions_json.cpp
  precision_option.cpp
  view_options.cpp
)
target_link_libraries(mocast_cli PUBLIC mocast_viewer)
mocast_check_room(cli mocast_cli)

add_executable(mocast main.cpp)
target_link_libraries(mocast PRIVATE mocast_cli)
set_target_properties(mocast PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
