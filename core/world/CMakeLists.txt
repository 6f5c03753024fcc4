# fullback_world: the noisy world model (see / sense_body / hear) and the fullstate world model.
add_library(fullback_world STATIC
  src/landmarks.cpp
  src/distance_interval.cpp
  src/self_localizer.cpp
  src/object_filter.cpp
  src/player_tracker.cpp
  src/referee_tracker.cpp
  src/derived_state.cpp
  src/self_motion.cpp
  src/kick_model.cpp
  src/world_model.cpp
  src/fullstate_world_model.cpp
  src/accuracy_recorder.cpp
  src/belief_recorder.cpp
  src/team_talk.cpp
)
add_library(Fullback::world ALIAS fullback_world)
set_target_properties(fullback_world PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(fullback_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_world PUBLIC fullback_protocol fullback_sdk Eigen3::Eigen PRIVATE fullback_warnings)
