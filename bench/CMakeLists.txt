# Benchmarks that scripts/bench runs (peers beside them live in bench/node). bench_motion links
# the motion layer only: no LibTorch, no GL, so its numbers are the readers' and FK's own.
add_executable(bench_motion motion_bench.cpp)
target_link_libraries(bench_motion PRIVATE mocast_motion)
# bench_export: mocast's GIF writer on PNG frames (the peer is ffmpeg palettegen + paletteuse).
add_executable(bench_export export_bench.cpp)
target_link_libraries(bench_export PRIVATE mocast_app_core)
