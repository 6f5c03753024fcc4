# Tactical view plugin: "this situation -> this view decision", and a smoke test loading the
# real fullback-view-tactical.so.
fullback_add_plugin_test(tactical_view_test
  SOURCES tactical_view_test.cpp tactical_smoke_test.cpp
  PLUGINS view/tactical
  LINK fullback_plugin_host)

# The predictor-guided mode, with the real dnn predictor on a hand-written weights file.
fullback_add_plugin_test(guided_view_test
  SOURCES guided_view_test.cpp
  PLUGINS view/tactical predictor/dnn)
target_compile_definitions(guided_view_test PRIVATE FULLBACK_VIEW_TEST_DATA="${FULLBACK_TEST_DATA_DIR}/view")
