# fullback_team_config: reads and checks team and role TOML files (players, roles and their slot
# plugins, [coach], [dataset], logging), every error at file:line:column. The plugin host, the
# online coach and fullback-team read the team file through it; it loads no plugin.
add_library(fullback_team_config STATIC src/team_config.cpp)
add_library(Fullback::team_config ALIAS fullback_team_config)
target_include_directories(fullback_team_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_team_config PUBLIC fullback_sdk PRIVATE fullback_warnings tomlplusplus::tomlplusplus)
