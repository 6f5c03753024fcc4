# Formation move plugin: the formation file and triangulation, "this situation -> this decision",
# a smoke test loading the real fullback-move-formation.so, and the shipped formation_* roles.
fullback_add_plugin_test(formation_move_test
  SOURCES formation_test.cpp formation_move_test.cpp formation_smoke_test.cpp formation_roles_test.cpp
  PLUGINS move/formation view/tactical kick/starter_kick
  LINK fullback_plugin_host)
target_compile_definitions(formation_move_test PRIVATE
  FULLBACK_FORMATIONS_DIR="${PROJECT_SOURCE_DIR}/config/formations"
  FULLBACK_ROLES_DIR="${PROJECT_SOURCE_DIR}/config/roles"
  FULLBACK_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
