# fullback_param_wire: the server's parameter messages on the wire. The tables of wire names,
# from which protocol version each is sent and the member it sets, made from the SDK's parameter
# lists (sdk/include/fullback/sdk/params/*.def); a member set from its wire text; numbers printed
# as the server prints them. The protocol decoder reads the messages with it, the simulator's
# server reads its options and writes the messages: no plugin needs it, so it is not part of
# the SDK.
add_library(fullback_param_wire STATIC src/param_table.cpp)
add_library(Fullback::param_wire ALIAS fullback_param_wire)
target_include_directories(fullback_param_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fullback_param_wire PUBLIC fullback_sdk PRIVATE fullback_warnings)
