# World-model accuracy tooling: transcript replay (also used by tests/world and bench/world),
# and fullback-wm-accuracy, which compares the noisy WM with the fullstate truth.
add_library(fullback_wm_replay STATIC
  src/sent_commands.cpp
  src/transcript.cpp
  src/replayer.cpp
  src/accuracy_summary.cpp
)
target_include_directories(fullback_wm_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_wm_replay PUBLIC fullback_world fullback_protocol fullback_sdk PRIVATE fullback_warnings)

add_executable(fullback-wm-accuracy src/main.cpp)
target_link_libraries(fullback-wm-accuracy PRIVATE fullback_wm_replay fullback_warnings)
set_target_properties(fullback-wm-accuracy PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
