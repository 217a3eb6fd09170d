# mocast_session: one clip, the models opened on it and their forecasts (Session); opening models
# through the LibTorch plugin (loaded with dlopen on first use), the shipped joint maps, where
# mocast's own files are, the demo. No GL, no ImGui, no CLI11.
find_package(nlohmann_json 3 REQUIRED)
add_library(mocast_session STATIC
  clip_check.cpp
  blend_fit.cpp
  clip_benchmark.cpp
  demo.cpp
  joint_maps.cpp
  landmarks.cpp
  model_fit.cpp
  model_picker.cpp
  past_backwards.cpp
  model_plugin.cpp
  predictors.cpp
  resources.cpp
  session.cpp
  session_mapped.cpp
)
target_link_libraries(mocast_session PUBLIC mocast_motion mocast_model_core nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
mocast_check_room(session mocast_session)
