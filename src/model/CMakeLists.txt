# mocast_model_core: the model side that needs no LibTorch (DCT, datasets, protocols, evaluation,
# checkpoint metadata, the state-dict reader, zero-velocity, siMLPe's weights and network).
# mocast_model: the LibTorch part (GCNs, training, import), a shared library that the app loads
# with dlopen and that torch-linked tests link directly. No GL anywhere here.
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

add_library(mocast_model_core STATIC
  averaged_predictor.cpp
  blended_predictor.cpp
  bvh_collection.cpp
  checkpoint_meta.cpp
  dataset.cpp
  dct.cpp
  evaluate.cpp
  joint_set_meta.cpp
  model_spec.cpp
  numpy_random.cpp
  precision.cpp
  predictor.cpp
  protocol.cpp
  simlpe_net.cpp
  simlpe_weights.cpp
  state_dict.cpp
  train_config.cpp
)
target_link_libraries(mocast_model_core PUBLIC mocast_motion nlohmann_json::nlohmann_json PkgConfig::LIBZIP)
set_target_properties(mocast_model_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# siMLPe's kernel, like the GCNs' fused ops, is built for this machine's vector units, at their
# full width: clang's default for AVX-512 CPUs splits the kernel's 16-float vectors into halves.
set_source_files_properties(simlpe_net.cpp PROPERTIES
  COMPILE_OPTIONS "-O3;-march=native;-mprefer-vector-width=512;-fno-math-errno")
mocast_check_room(model mocast_model_core)

if(MOCAST_WITH_TORCH)
  add_library(mocast_model SHARED
    gcn_modules.cpp
    gcn_ops.cpp
    gcn_predictor.cpp
    packed_graph_conv.cpp
    plugin.cpp
    simlpe_predictor.cpp
    tensor_cache.cpp
    thread_budget.cpp
    train_progress.cpp
    trainer.cpp
    training_data.cpp
    weight_average.cpp
  )
  # oneDNN is the library LibTorch itself runs bfloat16 GEMMs with (the same libdnnl.so.2);
  # mocast calls it directly to keep packed weights and primitives between calls.
  find_package(dnnl CONFIG REQUIRED)
  # GNU OpenMP, the runtime LibTorch and oneDNN run on: thread_budget.cpp sets per-thread team
  # sizes (the viewer's forecast workers, small products' primitives made single-threaded).
  find_library(MOCAST_GOMP NAMES libgomp.so.1 gomp REQUIRED)
  target_link_libraries(mocast_model PUBLIC mocast_model_core torch PRIVATE DNNL::dnnl ${MOCAST_GOMP})
  # The fused kernels are built for this machine's vector units (mocast is always built where it
  # runs, by scripts/setup).
  set_source_files_properties(gcn_ops.cpp PROPERTIES COMPILE_OPTIONS "-O3;-march=native;-fno-math-errno")
  set_target_properties(mocast_model PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
