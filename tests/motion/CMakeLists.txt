# Motion-layer tests: readers, writers, FK, units, joint sets. No LibTorch. One binary; each
# GoogleTest case is its own ctest test, named motion.<Suite>.<Test>.
find_package(nlohmann_json 3 REQUIRED)

add_executable(test_motion
  test_bvh_policy.cpp
  test_fk_reference.cpp
  test_joint_maps.cpp
  test_malformed.cpp
  test_real_data.cpp
  test_resample.cpp
  test_round_trip.cpp
  test_units.cpp
)
target_link_libraries(test_motion PRIVATE mocast_motion nlohmann_json::nlohmann_json GTest::gtest_main)
mocast_test_target(test_motion)
gtest_discover_tests(test_motion
  TEST_PREFIX "motion."
  TEST_LIST test_motion_TESTS
  PROPERTIES TIMEOUT 300
  DISCOVERY_TIMEOUT 60)
# PROPERTIES would split the MOCAST_TEST_ENV list into separate properties: set it from a ctest
# include file that runs after discovery, on the discovered list.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/test_motion_env.cmake"
  "set_tests_properties(\${test_motion_TESTS} PROPERTIES ENVIRONMENT [==[${MOCAST_TEST_ENV}]==])\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/test_motion_env.cmake")
