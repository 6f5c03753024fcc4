# kick plugin "chain": best-first action-chain search (docs/kick_chain.md).
fullback_add_plugin(chain KIND kick SOURCES
  chain_plugin.cpp chain_config.cpp chain_search.cpp evaluator.cpp execute.cpp generators.cpp
  reach_model.cpp scene.cpp pass_generator.cpp dribble_generator.cpp hold_generator.cpp shoot_generator.cpp)
target_include_directories(fullback-kick-chain-objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
