# mocast_scene: what a frame shows, built from a session (skeletons, colours, legend, heat), and
# frames drawn offscreen (OSMesa) for render and export.
add_library(mocast_scene STATIC
  framing.cpp
  offscreen_frames.cpp
  onion.cpp
  palette.cpp
  scene_builder.cpp
)
target_link_libraries(mocast_scene PUBLIC mocast_session mocast_render)
mocast_check_room(scene mocast_scene)
