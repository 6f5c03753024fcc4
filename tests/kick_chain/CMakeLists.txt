# kick plugin "chain": scenario tests (this situation -> this decision), search budgets,
# params, the real .so through the host, and zero allocations per warm decision.
fullback_add_plugin_test(kick_chain_test
  SOURCES chain_scenario_test.cpp chain_execution_test.cpp chain_search_test.cpp chain_params_test.cpp chain_smoke_test.cpp
  PLUGINS kick/chain
  LINK fullback_plugin_host)
target_compile_definitions(kick_chain_test PRIVATE
  FULLBACK_KICK_CHAIN_TOML="${PROJECT_SOURCE_DIR}/config/kick_chain/chain.toml")

# Its own binary: it links the counting global operator new (tests/common).
fullback_add_plugin_test(kick_chain_alloc_test SOURCES chain_alloc_test.cpp PLUGINS kick/chain LINK fullback_test_counting_new)
