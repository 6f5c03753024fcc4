# libfullback-sdk.so: the public face for plugin authors. Links nothing but the C++ runtime.
add_library(fullback_sdk SHARED
  src/params.cpp
  src/types.cpp
)
add_library(Fullback::sdk ALIAS fullback_sdk)
set_target_properties(fullback_sdk PROPERTIES
  OUTPUT_NAME fullback-sdk
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(fullback_sdk PRIVATE FULLBACK_SDK_BUILDING)
target_include_directories(fullback_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fullback_sdk PRIVATE fullback_warnings)
target_compile_features(fullback_sdk PUBLIC cxx_std_20)

# Skills (issue #5): physics helpers and body skills over a WorldState.
target_sources(fullback_sdk PRIVATE
  src/skills/physics.cpp
  src/skills/turn_to.cpp
  src/skills/go_to_point.cpp
  src/skills/smart_kick.cpp
  src/skills/hold_ball.cpp
  src/skills/dribble.cpp
  src/skills/self_intercept.cpp
  src/skills/intercept_table.cpp
  src/skills/tackle.cpp
  src/skills/goalie_catch.cpp
)
