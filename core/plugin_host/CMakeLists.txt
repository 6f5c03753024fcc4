# fullback_plugin_host: loads plugin .so files (Boost.DLL, in one source file) and runs the
# plugins a role of the team file (core/team_config) names as the player's DecisionMaker.
add_library(fullback_plugin_host STATIC
  src/load_error.cpp
  src/plugin_registry.cpp
  src/plugin_decision_maker.cpp
  src/team_decision_maker.cpp
)
add_library(Fullback::plugin_host ALIAS fullback_plugin_host)
target_include_directories(fullback_plugin_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_plugin_host
  # Only core/agent's DecisionMaker contract, not its runtime: the plugin host, its tests and
  # the tools stay free of the protocol, world and session code.
  PUBLIC fullback_sdk fullback_team_config fullback_decision_maker
  PRIVATE fullback_warnings Boost::headers)
# BOOST_DLL_USE_STD_FS: Boost.DLL takes std::filesystem paths instead of boost::filesystem, so
# nothing from Boost needs linking (Boost.DLL is header-only then).
target_compile_definitions(fullback_plugin_host PRIVATE
  BOOST_DLL_USE_STD_FS
  FULLBACK_BUILD_PLUGIN_DIR="${FULLBACK_PLUGIN_OUTPUT_DIR}"
  FULLBACK_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/fullback/plugins")
