# mocast_viewer: the window (GLFW + Dear ImGui): panels, plots, the viewer's command table, the
# Export dialog, the script runner that the GUI tests drive, settings.
add_library(mocast_viewer STATIC
  commands.cpp
  comparison.cpp
  export_dialog.cpp
  flat_fills.cpp
  joint_table.cpp
  panels.cpp
  plot_texture.cpp
  plot_widgets.cpp
  script.cpp
  script_steps.cpp
  settings.cpp
  viewer.cpp
)
target_link_libraries(mocast_viewer PUBLIC mocast_export)
mocast_check_room(viewer mocast_viewer)
