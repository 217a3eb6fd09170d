# mocast_motion: clips, skeletons, readers and writers, FK, units, metrics. Plain C++: no LibTorch,
# no GL.
find_package(glm REQUIRED)

add_library(mocast_motion STATIC
  bvh_reader.cpp
  bvh_from_positions.cpp
  bvh_writer.cpp
  clip_finish.cpp
  dataset_skeletons.cpp
  expmap_reader.cpp
  file_io.cpp
  fk.cpp
  joint_set.cpp
  load.cpp
  metrics.cpp
  result.cpp
  skeleton.cpp
  synthetic_walk.cpp
  units.cpp
)
target_include_directories(mocast_motion PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(mocast_motion PUBLIC glm::glm)
set_target_properties(mocast_motion PROPERTIES POSITION_INDEPENDENT_CODE ON)
