# Export tests: `mocast export` run as a subprocess on real clips with the zero-velocity model,
# its files read back by independent tools (giflib, ImageMagick identify, the Khronos validator
# and three.js under node, mocast's BVH reader), plus the export job called in-process to cancel.
find_package(nlohmann_json 3 REQUIRED)
find_package(GIF REQUIRED)

add_executable(test_export test_export.cpp)
target_link_libraries(test_export PRIVATE mocast_cli GIF::GIF nlohmann_json::nlohmann_json GTest::gtest_main)
mocast_test_target(test_export)
add_dependencies(test_export mocast)
gtest_discover_tests(test_export
  TEST_PREFIX "export."
  TEST_LIST test_export_TESTS
  PROPERTIES TIMEOUT 600
  DISCOVERY_TIMEOUT 60)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/test_export_env.cmake"
  "set_tests_properties(\${test_export_TESTS} PROPERTIES ENVIRONMENT [==[${MOCAST_TEST_ENV}]==])\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/test_export_env.cmake")
