# fullback_sim_server: the networked rcssserver-19-compatible server on top of fullback_sim_core.
find_package(ZLIB REQUIRED)  # (compression N), as rcssserver
add_library(fullback_sim_server STATIC
  src/coach_handler.cpp
  src/coach_view.cpp
  src/command_parser.cpp
  src/datagram_outbox.cpp
  src/datagram_reader.cpp
  src/game_log.cpp
  src/game_output.cpp
  src/hearing.cpp
  src/init_parser.cpp
  src/landmarks.cpp
  src/observer_commands.cpp
  src/param_messages.cpp
  src/player_handler.cpp
  src/process_launcher.cpp
  src/run_loop.cpp
  src/sensors.cpp
  src/server.cpp
  src/server_config.cpp
  src/server_core.cpp
  src/trainer_handler.cpp
  src/transport.cpp
)
add_library(Fullback::sim_server ALIAS fullback_sim_server)
target_include_directories(fullback_sim_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_sim_server
  PUBLIC fullback_sim_core fullback_sdk Boost::headers Threads::Threads
  PRIVATE ZLIB::ZLIB fullback_param_wire
  PRIVATE fullback_warnings)
target_compile_features(fullback_sim_server PUBLIC cxx_std_20)
