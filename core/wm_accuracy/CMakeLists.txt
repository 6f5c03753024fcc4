# fullback_wm_replay: world-model accuracy tooling. Replays a recorded transcript (what the
# server sent, what the player sent) through the WM and summarises its error against the
# fullstate truth. Used by fullback-wm-accuracy, tests/world and bench/world.
add_library(fullback_wm_replay STATIC
  src/sent_commands.cpp
  src/transcript.cpp
  src/replayer.cpp
  src/accuracy_summary.cpp
)
target_include_directories(fullback_wm_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_wm_replay PUBLIC fullback_world fullback_protocol fullback_sdk PRIVATE fullback_warnings)
