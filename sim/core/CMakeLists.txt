# fullback_sim_core: rcssserver 19 physics, referee and the in-process Simulator.
add_library(fullback_sim_core STATIC
  src/ball_stuck_referee.cpp
  src/catch_referee.cpp
  src/foul_referee.cpp
  src/illegal_defense_referee.cpp
  src/kick_prediction.cpp
  src/free_kick_referee.cpp
  src/motion.cpp
  src/offside_referee.cpp
  src/player_commands.cpp
  src/player_types.cpp
  src/penalty_referee.cpp
  src/referee.cpp
  src/referee_actions.cpp
  src/simulator.cpp
  src/step.cpp
  src/time_referee.cpp
  src/touch_referee.cpp
)
add_library(Fullback::sim_core ALIAS fullback_sim_core)
set_target_properties(fullback_sim_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(fullback_sim_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fullback_sim_core PUBLIC fullback_sdk PRIVATE fullback_warnings)
target_compile_features(fullback_sim_core PUBLIC cxx_std_20)
