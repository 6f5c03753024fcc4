# fullback_agent: the player runtime: timing, command bookkeeping, options, logging, the UDP
# client and the player and coach session loops over the protocol decoder / encoder and the
# world models. What decides is a DecisionMaker given to the session (the plugin host's).
add_library(fullback_agent STATIC
  src/coach_session.cpp
  src/command_legalizer.cpp
  src/command_tracker.cpp
  src/decision_timing.cpp
  src/latency_histogram.cpp
  src/log.cpp
  src/player_options.cpp
  src/player_session.cpp
  src/run_summary.cpp
  src/udp_client.cpp
)
add_library(Fullback::agent ALIAS fullback_agent)
target_include_directories(fullback_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_agent
  PUBLIC fullback_decision_maker fullback_protocol fullback_world fullback_sdk Boost::headers Threads::Threads
  PRIVATE fullback_warnings)

# fullback_decision_maker: the DecisionMaker contract (decision_maker.h, a header and the SDK
# types), what the plugin host implements without linking the player runtime.
add_library(fullback_decision_maker INTERFACE)
target_include_directories(fullback_decision_maker INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_decision_maker INTERFACE fullback_sdk)
