# "A crash found is a test case forever": replays every input under tests/fuzz/regressions/<target>/
# through the fuzz targets' entry points in the normal (non-fuzz) build. Torch-free.
add_executable(test_fuzz_regressions test_fuzz_regressions.cpp)
target_link_libraries(test_fuzz_regressions PRIVATE mocast_motion mocast_model_core GTest::gtest_main)
target_include_directories(test_fuzz_regressions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
mocast_test_target(test_fuzz_regressions)
add_test(NAME fuzz_regressions COMMAND test_fuzz_regressions)
set_tests_properties(fuzz_regressions PROPERTIES ENVIRONMENT "${MOCAST_TEST_ENV}" TIMEOUT 300)
