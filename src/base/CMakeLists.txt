# mocast_base: errors as values (Error, Result, Status, usage errors), file reading and atomic
# writing, and JSON text with places. Every other room builds on it; it knows none of them.
add_library(mocast_base STATIC
  file_io.cpp
  heap_policy.cpp
  json_text.cpp
  result.cpp
  sha256.cpp
  user_error.cpp
)
find_package(nlohmann_json 3 REQUIRED)
target_include_directories(mocast_base PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(mocast_base PUBLIC nlohmann_json::nlohmann_json)
set_target_properties(mocast_base PROPERTIES POSITION_INDEPENDENT_CODE ON)
mocast_check_room(base mocast_base)
