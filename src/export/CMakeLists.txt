# mocast_export: a forecast written to files. The job (what to write, checked and run), the worker
# (a job on a thread of its own, with progress and cancel), the frames, and the GIF and glTF
# writers.
find_package(GIF REQUIRED)  # Debian's giflib (libgif-dev)
add_library(mocast_export STATIC
  frames.cpp
  gif_writer.cpp
  gltf_writer.cpp
  job.cpp
  worker.cpp
)
target_link_libraries(mocast_export PUBLIC mocast_scene GIF::GIF)
mocast_check_room(export mocast_export)
