# CLI tests: run the built `mocast` binary as a subprocess (info, positions). The malformed-file
# table is shared with the motion tests (tests/motion/bvh_fixtures.h).
find_package(nlohmann_json 3 REQUIRED)

add_executable(test_app test_cli.cpp)
target_link_libraries(test_app PRIVATE mocast_motion nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(test_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../motion)
mocast_test_target(test_app)
add_dependencies(test_app mocast)
mocast_discover_tests(test_app PREFIX "app." TIMEOUT 300 ENV ${MOCAST_TEST_ENV})

# Mapped BVH clips with the committed CMU checkpoints, in process through the model plugin (links
# the app core, not LibTorch). Its own test so that it can run alone: ctest -R app_mapped_models.
add_executable(test_mapped_models test_mapped_models.cpp)
target_link_libraries(test_mapped_models PRIVATE mocast_session nlohmann_json::nlohmann_json GTest::gtest_main)
mocast_test_target(test_mapped_models)
add_dependencies(test_mapped_models mocast)
if(MOCAST_WITH_TORCH)
  add_dependencies(test_mapped_models mocast_model)
endif()
add_test(NAME app_mapped_models COMMAND test_mapped_models)
set_tests_properties(app_mapped_models PROPERTIES ENVIRONMENT "${MOCAST_TEST_ENV}" TIMEOUT 900)

# The session on mapped BVH clips with zero-velocity: in process, no plugin.
add_executable(test_mapped_session test_mapped_session.cpp)
target_link_libraries(test_mapped_session PRIVATE mocast_session GTest::gtest_main)
mocast_test_target(test_mapped_session)
add_test(NAME app_mapped_session COMMAND test_mapped_session)
set_tests_properties(app_mapped_session PROPERTIES ENVIRONMENT "${MOCAST_TEST_ENV}" TIMEOUT 300)

add_executable(test_session_cache test_session_cache.cpp)
target_link_libraries(test_session_cache PRIVATE mocast_session GTest::gtest_main)
mocast_test_target(test_session_cache)
add_test(NAME app_session_cache COMMAND test_session_cache)
set_tests_properties(app_session_cache PROPERTIES ENVIRONMENT "${MOCAST_TEST_ENV}" TIMEOUT 300)

# The viewer's forecasts with one thread per model, through the plugin, against one thread.
mocast_plugin_test(app_parallel_forecasts test_parallel_forecasts.cpp LINK mocast_session
                   TIMEOUT 600 ENV ${MOCAST_TEST_ENV})

# The clip benchmark's baselines on a real clip against errors from FK alone: in process, no plugin.
add_executable(test_clip_benchmark test_clip_benchmark.cpp)
target_link_libraries(test_clip_benchmark PRIVATE mocast_session GTest::gtest_main)
mocast_test_target(test_clip_benchmark)
add_test(NAME app_clip_benchmark COMMAND test_clip_benchmark)
set_tests_properties(app_clip_benchmark PROPERTIES ENVIRONMENT "${MOCAST_TEST_ENV}" TIMEOUT 300)

# Models of different input lengths (LearnTraj, Dense-GCN, siMLPe) in one session, through the
# plugin.
mocast_plugin_test(app_mixed_inputs test_mixed_inputs.cpp LINK mocast_session TIMEOUT 600
                   ENV ${MOCAST_TEST_ENV})

# Framing, onion skin, joint names, the comparison list and the per-joint table on real clips,
# with zero-velocity and the committed LearnTraj checkpoint (through the plugin).
add_executable(test_scene_view test_scene_view.cpp)
target_link_libraries(test_scene_view PRIVATE mocast_viewer GTest::gtest_main)
mocast_test_target(test_scene_view)
add_dependencies(test_scene_view mocast)
if(MOCAST_WITH_TORCH)
  add_dependencies(test_scene_view mocast_model)
endif()
mocast_discover_tests(test_scene_view PREFIX "app." TIMEOUT 300 ENV ${MOCAST_TEST_ENV})

# The picker's average of two committed H3.6M checkpoints on a real S5 clip: the mean of their
# own forecasts, no further from the clip than their mean error; a pair of another window refused.
mocast_plugin_test(app_averaged_models test_averaged_models.cpp LINK mocast_session TIMEOUT 300
                   ENV ${MOCAST_TEST_ENV})
# The pick's blend with the baselines on a real S5 clip, through the plugin: no worse on its past
# than the model or either baseline, and no worse than a brute-force search over its weights.
mocast_plugin_test(app_baseline_blend test_baseline_blend.cpp LINK mocast_session TIMEOUT 300
                   ENV ${MOCAST_TEST_ENV})

add_executable(test_past_backwards test_past_backwards.cpp)
target_link_libraries(test_past_backwards PRIVATE mocast_session GTest::gtest_main)
mocast_test_target(test_past_backwards)
mocast_discover_tests(test_past_backwards PREFIX "app." TIMEOUT 300 ENV ${MOCAST_TEST_ENV})
