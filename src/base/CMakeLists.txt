# mocast_base: errors as values (Error, Result, Status, usage errors) and file reading and atomic
# writing. Every other room builds on it; it knows none of them.
add_library(mocast_base STATIC
  file_io.cpp
  heap_policy.cpp
  result.cpp
  sha256.cpp
  user_error.cpp
)
target_include_directories(mocast_base PUBLIC ${CMAKE_SOURCE_DIR}/src)
set_target_properties(mocast_base PROPERTIES POSITION_INDEPENDENT_CODE ON)
mocast_check_room(base mocast_base)
