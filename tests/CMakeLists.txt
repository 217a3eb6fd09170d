# Tests mirror the modules: motion (no LibTorch), model (LibTorch: one process per binary, as
# LibTorch costs ~0.6 s per process), render and app. Real data is read in place from
# the shared data folder (MOCAST_SHARED_DATA, docs/data.md §7); a missing folder fails loudly.
find_package(GTest REQUIRED)
include(GoogleTest)

set(MOCAST_TEST_ENV
  "MOCAST_SHARED_DATA=${MOCAST_SHARED_DATA}"
  "MOCAST_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "MOCAST_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "MOCAST_HOME=${CMAKE_SOURCE_DIR}")

# Every test binary gets the support header and the default locations.
function(mocast_test_target target)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_compile_definitions(${target} PRIVATE
    MOCAST_DEFAULT_SHARED_DATA="${MOCAST_SHARED_DATA}"
    MOCAST_DEFAULT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MOCAST_DEFAULT_BUILD_DIR="${CMAKE_BINARY_DIR}")
endfunction()

# A test binary that runs the committed checkpoints in process through the model plugin (so it
# is registered only where the plugin is built), as one ctest test.
#   mocast_plugin_test(app_mixed_inputs test_mixed_inputs.cpp LINK mocast_session TIMEOUT 600
#                      ENV ${MOCAST_TEST_ENV})
function(mocast_plugin_test name source)
  cmake_parse_arguments(ARG "" "LINK;TIMEOUT" "ENV" ${ARGN})
  get_filename_component(target ${source} NAME_WE)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${ARG_LINK} GTest::gtest_main)
  mocast_test_target(${target})
  add_dependencies(${target} mocast)
  if(MOCAST_WITH_TORCH)
    add_dependencies(${target} mocast_model)
    add_test(NAME ${name} COMMAND ${target})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${ARG_ENV}" TIMEOUT ${ARG_TIMEOUT})
  endif()
endfunction()

# Registers each GoogleTest case of `target` as its own ctest test, with an environment list.
# gtest_discover_tests(PROPERTIES ENVIRONMENT ...) would split the list into separate properties,
# so the environment is set from a ctest include file that runs after discovery.
#   mocast_discover_tests(target PREFIX "motion." TIMEOUT 300 ENV ${MOCAST_TEST_ENV})
function(mocast_discover_tests target)
  cmake_parse_arguments(ARG "" "PREFIX;TIMEOUT" "ENV" ${ARGN})
  gtest_discover_tests(${target} TEST_PREFIX "${ARG_PREFIX}" TEST_LIST ${target}_TESTS
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} DISCOVERY_TIMEOUT 60)
  set(env_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_env.cmake")
  file(WRITE "${env_file}" "set_tests_properties(\${${target}_TESTS} PROPERTIES ENVIRONMENT [==[${ARG_ENV}]==])\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${env_file}")
endfunction()

add_subdirectory(motion)
add_subdirectory(model)
add_subdirectory(app)
add_subdirectory(export)  # mocast export: GIF, glTF/GLB, BVH, PNG frames
add_subdirectory(fuzz/replay)  # replays tests/fuzz/regressions (the fuzz targets: MOCAST_FUZZ)
add_subdirectory(render)   # golden images and the viewer under Xvfb
add_subdirectory(python)   # mocast_torch (python/): DDP training, eval and forecasts against mocast
