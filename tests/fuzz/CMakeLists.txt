# libFuzzer targets, one per reader: fuzz_bvh (parseBvh), fuzz_expmap (parseExpmap) and
# fuzz_state_dict (model::readStateDictBytes), plus fuzz_dump_seeds for the corpus seeds. Built
# when MOCAST_FUZZ=ON, with clang's -fsanitize=fuzzer,address,undefined; scripts/fuzz configures
# build-fuzz with MOCAST_WITH_TORCH=OFF MOCAST_TESTS=OFF MOCAST_SANITIZE=ON and runs them.
# The regressions under regressions/<target>/ are replayed by the normal build's ctest
# (replay/CMakeLists.txt).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MOCAST_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# The readers' own code needs coverage instrumentation, or libFuzzer only sees the harness; and
# UBSan findings must stop the run so that libFuzzer records the input.
set(MOCAST_FUZZ_FLAGS -fno-sanitize-recover=all -fno-omit-frame-pointer)
foreach(lib mocast_motion mocast_model_core)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${MOCAST_FUZZ_FLAGS})
endforeach()

foreach(target bvh expmap state_dict)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE mocast_motion mocast_model_core)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined ${MOCAST_FUZZ_FLAGS})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

add_executable(fuzz_dump_seeds dump_seeds.cpp)
target_include_directories(fuzz_dump_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../motion)
