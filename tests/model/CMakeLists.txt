# Model tests, against independent references (tests/reference/*.py, run with Debian's
# /usr/bin/python3, which has torch and numpy) and real data in the shared data folder.
#  - test_model_core: DCT, parameter arithmetic, numpy-exact test windows, evaluation, checkpoint
#    metadata. Links mocast_model_core only: no LibTorch start-up.
#  - test_model_torch: everything that needs LibTorch, as ONE process (LibTorch costs ~0.6 s per
#    process): the fused op, both GCNs against PyTorch, weights in and out, bad checkpoints,
#    training, `mocast predict`, `mocast train` on a BVH collection (through a map and with its own
#    joints), siMLPe with its authors' weights.
# Both run build/mocast as a subprocess for the CLI contracts, so they depend on it.
add_executable(test_model_core
  test_baselines.cpp
  test_checkpoint_meta.cpp
  test_dct.cpp
  test_evaluate.cpp
  test_model_spec.cpp
  test_precision.cpp
  test_protocol.cpp
  test_sha256.cpp
  test_train_config_errors.cpp
)
target_link_libraries(test_model_core PRIVATE mocast_model_core GTest::gtest_main)
mocast_test_target(test_model_core)
add_dependencies(test_model_core mocast)
if(MOCAST_WITH_TORCH)
  # `mocast eval --checkpoint` reads meta.json inside the plugin.
  add_dependencies(test_model_core mocast_model)
  target_compile_definitions(test_model_core PRIVATE MOCAST_TEST_WITH_PLUGIN=1)
endif()
add_test(NAME model_core COMMAND test_model_core)
set_tests_properties(model_core PROPERTIES ENVIRONMENT "${MOCAST_TEST_ENV}" TIMEOUT 600)

if(MOCAST_WITH_TORCH)
  add_executable(test_model_torch
    test_bad_checkpoints.cpp
    test_bvh_own_joints.cpp
    test_bvh_training.cpp
    test_checkpoint_roundtrip.cpp
    test_committed_checkpoints.cpp
    test_gcn_ops.cpp
    test_gcn_reference.cpp
    test_graph_conv.cpp
    test_overfit.cpp
    test_padding.cpp
    test_predict_cli.cpp
    test_simlpe.cpp
    test_tensor_cache.cpp
    test_thread_budget.cpp
    test_train_resume.cpp
    test_mirror.cpp
    test_slowed.cpp
    test_weight_average.cpp
  )
  target_link_libraries(test_model_torch PRIVATE mocast_model GTest::gtest_main)
  mocast_test_target(test_model_torch)
  add_dependencies(test_model_torch mocast mocast_model)
  add_test(NAME model_torch COMMAND test_model_torch)
  set_tests_properties(model_torch PROPERTIES ENVIRONMENT "${MOCAST_TEST_ENV}" TIMEOUT 1200)
endif()
