#pragma once
// One connected client of the server: its dedicated socket, its protocol state and what the
// handlers remember about it between datagrams. The server owns them; nothing outlives it.
#include <memory>

#include <zlib.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include <fullback/sdk/types.h>
#include <fullback/sim/server/sensors.h>

namespace fullback::sim::server {

using udp = boost::asio::ip::udp;

enum class ClientKind { Player, Coach, Trainer };

struct Client {
  Client(boost::asio::io_context& io, ClientKind k) : kind(k), sock(io) {}
  ClientKind kind;
  udp::socket sock;                   ///< connected to `peer`: only its datagrams arrive here
  udp::endpoint peer;
  int version = 19;
  Side side = Side::Neutral;          ///< players and online coaches
  int unum = 0;
  int index = -1;                     ///< player slot
  bool alive = true;
  bool waiting_done = false;          ///< synch mode: (think) sent, (done) not yet received
  int see_counter = 1000;             ///< cycles since the last see (large: first see at once)
  SensorExtras extras;
  bool ear_complete[2] = {true, true};   ///< player hearing per team [our, opp]
  bool ear_partial[2] = {false, false};
  bool eye = false;                   ///< coach / trainer: global view every cycle
  bool ear = false;                   ///< trainer: hear messages
  int clang_min = 0, clang_max = 0;   ///< player's declared clang range
  int compression = -1;               ///< zlib level after (compression N), -1 = off
  std::unique_ptr<z_stream, void (*)(z_stream*)> inflater{nullptr, [](z_stream* z) { inflateEnd(z); delete z; }};
};

}  // namespace fullback::sim::server
