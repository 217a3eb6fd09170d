# mocast_motion: clips, skeletons, readers and writers, FK, units, metrics. Plain C++: no LibTorch,
# no GL.
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(mocast_motion STATIC
  bvh_reader.cpp
  bvh_from_positions.cpp
  bvh_writer.cpp
  clip_finish.cpp
  dataset_skeletons.cpp
  expmap_reader.cpp
  fk.cpp
  humanoid.cpp
  joint_map.cpp
  joint_set.cpp
  load.cpp
  local_poses.cpp
  mapped_motion.cpp
  metrics.cpp
  node_mirror.cpp
  own_joints.cpp
  skeleton.cpp
  structure_map.cpp
  synthetic_walk.cpp
  units.cpp
)
target_include_directories(mocast_motion PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(mocast_motion PUBLIC mocast_base glm::glm PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(mocast_motion PROPERTIES POSITION_INDEPENDENT_CODE ON)
mocast_check_room(motion mocast_motion)
