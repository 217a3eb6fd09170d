# CLI tests: run the built `mocast` binary as a subprocess (info, positions). The malformed-file
# table is shared with the motion tests (tests/motion/bvh_fixtures.h).
find_package(nlohmann_json 3 REQUIRED)

add_executable(test_app test_cli.cpp)
target_link_libraries(test_app PRIVATE mocast_motion nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../motion)
mocast_test_target(test_app)
add_dependencies(test_app mocast)
mocast_discover_tests(test_app PREFIX "app." TIMEOUT 300 ENV ${MOCAST_TEST_ENV})
