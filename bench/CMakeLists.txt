# Benchmarks that scripts/bench runs (peers beside them live in bench/node). bench_motion links
# the motion layer only: no LibTorch, no GL, so its numbers are the readers' and FK's own.
add_executable(bench_motion motion_bench.cpp)
target_link_libraries(bench_motion PRIVATE mocast_motion)
# bench_export: mocast's GIF writer on PNG frames (the peer is ffmpeg palettegen + paletteuse).
add_executable(bench_export export_bench.cpp)
target_link_libraries(bench_export PRIVATE mocast_export)

# bench_model links the LibTorch model library; only a torch-enabled build (scripts/bench model
# uses build-bench-torch) has it.
if(MOCAST_WITH_TORCH)
  add_executable(bench_model model_bench.cpp)
  target_link_libraries(bench_model PRIVATE mocast_model)
endif()

# bench_render draws through the app's offscreen path (OSMesa), the same as `mocast render`.
add_executable(bench_render render_bench.cpp)
target_link_libraries(bench_render PRIVATE mocast_scene)
