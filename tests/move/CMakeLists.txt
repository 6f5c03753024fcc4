# Formation move plugin: the formation file and triangulation, "this situation -> this decision",
# and a smoke test loading the real fullback-move-formation.so.
fullback_add_plugin_test(formation_move_test
  SOURCES formation_test.cpp formation_move_test.cpp formation_smoke_test.cpp
  PLUGINS move/formation
  LINK fullback_plugin_host)
target_compile_definitions(formation_move_test PRIVATE
  FULLBACK_FORMATIONS_DIR="${PROJECT_SOURCE_DIR}/config/formations")
