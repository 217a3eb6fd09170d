# Tests mirror the modules: motion (no LibTorch), model (LibTorch, one process per binary),
# render and app. Data comes from ../shared/data in place; a missing folder fails loudly.
find_package(GTest REQUIRED)
include(GoogleTest)

set(MOCAST_TEST_ENV "MOCAST_SHARED_DATA=${MOCAST_SHARED_DATA};MOCAST_SOURCE_DIR=${CMAKE_SOURCE_DIR};MOCAST_BUILD_DIR=${CMAKE_BINARY_DIR}")

if(MOCAST_WITH_TORCH)
  add_executable(test_model_torch
    model/test_gcn_ops.cpp
  )
  target_link_libraries(test_model_torch PRIVATE mocast_model GTest::gtest_main)
  # One process for the whole binary: LibTorch costs ~0.6 s per process.
  add_test(NAME model_torch COMMAND test_model_torch)
  set_tests_properties(model_torch PROPERTIES ENVIRONMENT "${MOCAST_TEST_ENV}" TIMEOUT 900)
endif()
