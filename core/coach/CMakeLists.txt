# fullback_coach: the online coach's decisions (player type profiles, the assignment policy,
# the server's substitution limits) without sockets; apps/coach runs it on a UDP connection.
add_library(fullback_coach STATIC
  src/type_profile.cpp
  src/type_choice.cpp
  src/substitution_ledger.cpp
  src/coach_settings.cpp
  src/online_coach.cpp
  src/coach_options.cpp
)
add_library(Fullback::coach ALIAS fullback_coach)
target_include_directories(fullback_coach PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_coach PUBLIC fullback_sdk fullback_protocol fullback_team_config PRIVATE fullback_warnings)
