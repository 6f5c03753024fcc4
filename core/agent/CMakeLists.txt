# fullback_agent: the player runtime. The pure pieces (timing, command bookkeeping, options,
# logging, the built-in behaviour) build on the SDK alone; the session loops also need the
# protocol decoder/encoder and the world models.
add_library(fullback_agent STATIC
  src/builtin_behaviour.cpp
  src/command_legalizer.cpp
  src/command_tracker.cpp
  src/decision_timing.cpp
  src/home_formation.cpp
  src/latency_histogram.cpp
  src/log.cpp
  src/player_options.cpp
  src/run_summary.cpp
  src/udp_client.cpp
)
add_library(Fullback::agent ALIAS fullback_agent)
target_include_directories(fullback_agent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_agent PUBLIC fullback_sdk Boost::headers Threads::Threads PRIVATE fullback_warnings)

# core/ adds its children in name order, so agent comes before protocol and world: decide by
# the presence of their build files, the targets are resolved at generation time.
set(_fb_core ${CMAKE_CURRENT_SOURCE_DIR}/..)
if(EXISTS ${_fb_core}/protocol/CMakeLists.txt)
  target_link_libraries(fullback_agent PUBLIC fullback_protocol)
else()
  target_include_directories(fullback_agent PUBLIC ${_fb_core}/protocol/include)  # message structs only
endif()
if(EXISTS ${_fb_core}/protocol/CMakeLists.txt AND EXISTS ${_fb_core}/world/CMakeLists.txt)
  set(FULLBACK_AGENT_HAS_SESSION ON CACHE INTERNAL "the player session loop can be built")
  target_sources(fullback_agent PRIVATE src/player_session.cpp src/coach_session.cpp)
  target_link_libraries(fullback_agent PUBLIC fullback_world)
  target_compile_definitions(fullback_agent PUBLIC FULLBACK_AGENT_HAS_SESSION=1)
else()
  set(FULLBACK_AGENT_HAS_SESSION OFF CACHE INTERNAL "the player session loop can be built")
endif()
