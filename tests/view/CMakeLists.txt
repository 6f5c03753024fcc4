# Tactical view plugin: "this situation -> this view decision", and a smoke test loading the
# real fullback-view-tactical.so.
fullback_add_plugin_test(tactical_view_test
  SOURCES tactical_view_test.cpp tactical_smoke_test.cpp
  PLUGINS view/tactical
  LINK fullback_plugin_host)
