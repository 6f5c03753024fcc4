# Plugin tests: "this situation -> this decision", linking the plugins' object libraries
# (fullback_add_plugin_test), plus one smoke test per plugin loading its real .so.
fullback_add_plugin_test(starter_plugins_test
  SOURCES starter_positioning_test.cpp starter_kick_test.cpp starter_view_test.cpp linear_predictor_test.cpp
          plugin_files_smoke_test.cpp
  PLUGINS move/starter_positioning kick/starter_kick view/starter_view predictor/linear
  LINK fullback_plugin_host)
target_compile_definitions(starter_plugins_test PRIVATE
  FULLBACK_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/plugins")
