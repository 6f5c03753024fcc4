# fullback_protocol: zero-copy decoder of server messages and the command encoder.
add_library(fullback_protocol STATIC
  src/decoder.cpp
  src/see_parser.cpp
  src/sense_body_parser.cpp
  src/fullstate_parser.cpp
  src/hear_parser.cpp
  src/see_global_parser.cpp
  src/param_parser.cpp
  src/encoder.cpp
  src/team_message.cpp
)
add_library(Fullback::protocol ALIAS fullback_protocol)
set_target_properties(fullback_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(fullback_protocol PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fullback_protocol PUBLIC fullback_sdk PRIVATE fullback_param_wire fullback_warnings)

if(FULLBACK_FUZZ)
  add_subdirectory(fuzz)
endif()
