# fullback_replay: a game log (and what the players believed) as one self-contained HTML page;
# the page template is embedded at build time.
find_package(ZLIB REQUIRED)
set(_template ${CMAKE_CURRENT_SOURCE_DIR}/src/replay_template.html)
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/replay_template.cpp)
add_custom_command(OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DIN=${_template} -DOUT=${_embedded} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_template.cmake
  DEPENDS ${_template} ${CMAKE_CURRENT_SOURCE_DIR}/embed_template.cmake
  COMMENT "Embedding the replay page template")

add_library(fullback_replay STATIC src/column_codec.cpp src/frame_log.cpp src/belief_log.cpp src/replay_page.cpp src/match_replays.cpp
            ${_embedded})
target_include_directories(fullback_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_replay PUBLIC fullback_match PRIVATE fullback_sdk ZLIB::ZLIB fullback_warnings)
