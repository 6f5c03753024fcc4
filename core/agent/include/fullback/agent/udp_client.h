#pragma once
// The player's UDP socket (Boost.Asio). Sends NUL-terminated datagrams to the server, receives
// with a deadline, and after init follows the server to the dedicated port its reply came from
// (docs/protocol.md §1). SIGINT/SIGTERM can be watched on the same event loop, so a blocking
// receive returns Stopped instead of the process dying mid-cycle.
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace fullback::agent {

class UdpClient {
 public:
  enum class Recv { Message, Timeout, Stopped, Error };

  UdpClient();
  ~UdpClient();
  UdpClient(const UdpClient&) = delete;
  UdpClient& operator=(const UdpClient&) = delete;

  /// Resolves host:port (IPv4) and opens a socket on an ephemeral port. Error text, or empty.
  std::string open(const std::string& host, int port);
  /// Makes SIGINT and SIGTERM end the current and every later receive with Recv::Stopped.
  void watch_signals();

  /// Sends `text` plus the terminating NUL to the current peer.
  bool send(std::string_view text);
  /// Waits up to `timeout_ms` for one datagram; `size` excludes trailing NULs. The buffer
  /// gets a NUL after the text.
  Recv receive(std::span<char> buf, std::size_t& size, double timeout_ms);

  /// From now on, send to the address the last datagram came from (the dedicated port).
  void follow_last_sender();
  int peer_port() const;
  int last_sender_port() const;
  int local_port() const;
  bool stop_requested() const;
  int stop_signal() const;
  std::string last_error() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fullback::agent
