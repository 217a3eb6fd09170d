# Motion-layer tests: readers, writers, FK, units, joint sets. No LibTorch. One binary; each
# GoogleTest case is its own ctest test, named motion.<Suite>.<Test>.
find_package(nlohmann_json 3 REQUIRED)

add_executable(test_motion
  test_bvh_policy.cpp
  test_fk_reference.cpp
  test_joint_maps.cpp
  test_malformed.cpp
  test_number_parsing.cpp
  test_own_joints.cpp
  test_real_data.cpp
  test_resample.cpp
  test_reversed_past.cpp
  test_round_trip.cpp
  test_structure_map.cpp
  test_units.cpp
)
target_link_libraries(test_motion PRIVATE mocast_motion nlohmann_json::nlohmann_json GTest::gtest_main)
mocast_test_target(test_motion)
mocast_discover_tests(test_motion PREFIX "motion." TIMEOUT 300 ENV ${MOCAST_TEST_ENV})
