#pragma once
// A tiny UDP client for loopback tests: sends NUL-terminated text, receives with a timeout
// and remembers the source port of the first reply (the server's dedicated port).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fullback::sim::server::testing {

class UdpTestClient {
 public:
  explicit UdpTestClient(std::uint16_t server_port) : port_(server_port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }
  ~UdpTestClient() { if (fd_ >= 0) ::close(fd_); }
  UdpTestClient(const UdpTestClient&) = delete;
  UdpTestClient& operator=(const UdpTestClient&) = delete;

  /// Sends to the dedicated port once known, else to the shared port.
  void send(std::string_view text, bool nul = true) { send_to(dedicated_ ? dedicated_ : port_, text, nul); }
  void send_shared(std::string_view text) { send_to(port_, text, true); }
  /// Raw bytes, as they are (for compressed datagrams).
  void send_raw(std::string_view bytes) { send_to(dedicated_ ? dedicated_ : port_, bytes, false); }
  void send_to(std::uint16_t port, std::string_view text, bool nul) {
    std::string d(text);
    if (nul) d.push_back('\0');
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }

  /// One datagram without its trailing NUL, or nullopt after timeout_ms.
  std::optional<std::string> recv(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    char buf[16384];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const auto n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) return std::nullopt;
    last_port_ = ntohs(from.sin_port);
    if (!dedicated_ && last_port_ != port_) dedicated_ = last_port_;
    std::string s(buf, static_cast<std::size_t>(n));
    if (!s.empty() && s.back() == '\0') s.pop_back();
    return s;
  }
  /// Receives until a message starting with `prefix` (returned) or the timeout.
  std::optional<std::string> recv_until(std::string_view prefix, int timeout_ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < end) {
      const int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
          end - std::chrono::steady_clock::now()).count());
      auto m = recv(left > 0 ? left : 0);
      if (!m) return std::nullopt;
      if (m->rfind(prefix, 0) == 0) return m;
    }
    return std::nullopt;
  }
  std::uint16_t dedicated_port() const { return dedicated_; }
  std::uint16_t last_port() const { return last_port_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::uint16_t dedicated_ = 0;
  std::uint16_t last_port_ = 0;
};

}  // namespace fullback::sim::server::testing
