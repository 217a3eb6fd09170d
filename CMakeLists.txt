# mocast: human motion prediction viewer and toolkit. One folder of src/ per concern (a room),
# one CMake target each, linked in one direction; cmake/rooms.cmake fails the build when a room
# includes one it may not (README.md, Layout). Dependencies are Debian packages only
# (scripts/packages.txt).
cmake_minimum_required(VERSION 3.18)
project(mocast VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)  # LibTorch 1.13 headers fail under clang in C++20 mode
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOCAST_TESTS "Build the test suite" ON)
option(MOCAST_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(MOCAST_SANITIZE "Build with ASan+UBSan" OFF)
option(MOCAST_WITH_TORCH "Build the LibTorch model library" ON)
option(MOCAST_BENCH "Build the benchmarks that scripts/bench runs" ON)

option(MOCAST_WERROR "Treat warnings as errors (on in CI: the build has no warnings)" ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(MOCAST_WERROR)
  add_compile_options(-Werror)
endif()
if(MOCAST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(MOCAST_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Real motion data (read in place)")

if(MOCAST_WITH_TORCH)
  find_package(Torch REQUIRED)  # here, so that its imported targets are visible to tests too
endif()

include(cmake/rooms.cmake)
foreach(room ${MOCAST_ROOMS})
  add_subdirectory(src/${room})
endforeach()

if(MOCAST_BENCH)
  add_subdirectory(bench)
endif()
if(MOCAST_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOCAST_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
