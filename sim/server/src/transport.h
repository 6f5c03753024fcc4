#pragma once
// The server's sockets: the three shared ports (players, trainer, online coaches), one
// connected socket per client after its init, a single epoll set over all of them, batched
// receive (recvmmsg) and send (sendmmsg), and zlib after a client's (compression N).
#include <sys/epoll.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/sim/server/datagram_outbox.h>
#include <fullback/sim/server/datagram_reader.h>
#include <fullback/sim/server/text_buffer.h>

#include "client.h"

namespace fullback::sim::server {

enum class SharedPort { Player, Trainer, Coach };

/// What the transport hands received datagrams to.
class DatagramHandler {
 public:
  virtual ~DatagramHandler() = default;
  /// A datagram on a shared port (an init, or a stray message) from `from`.
  virtual void on_shared_port(SharedPort port, std::string_view datagram, const udp::endpoint& from) = 0;
  /// A datagram from a registered client, already inflated if it compresses.
  virtual void on_client(Client& client, std::string_view datagram) = 0;
};

class Transport {
 public:
  static constexpr std::size_t kMaxDatagram = 8192;

  Transport();
  ~Transport();
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  /// Binds the shared ports on `host` (port 0 = any free port).
  bool open(const std::string& host, int player_port, int trainer_port, int coach_port, std::string& error);
  std::uint16_t port(SharedPort p) const;

  /// A new client with its own socket connected to `peer`; nullptr if the socket failed.
  Client* add_client(ClientKind kind, const udp::endpoint& peer);
  /// True if a live client has that address.
  bool registered(const udp::endpoint& peer) const;
  const std::vector<std::unique_ptr<Client>>& clients() const { return clients_; }

  /// Queues `b` (a NUL is appended) for the client, compressed if it asked for it.
  void send(Client& c, TextBuffer& b);
  /// Answers on a shared port at once (init errors: the sender is no client).
  void reply_shared(SharedPort p, const udp::endpoint& to, std::string_view text);
  /// After (compression N) was acknowledged: compress to the client, inflate from it.
  bool start_compression(Client& c, int level);

  /// Sends what is queued, waits up to timeout_ms for datagrams on any socket, hands every
  /// datagram that arrived to `handler`, and sends the replies queued meanwhile.
  void poll(int timeout_ms, DatagramHandler& handler);
  void flush() { outbox_.flush(); }

 private:
  udp::socket& shared(SharedPort p);
  void watch(int fd, std::uint64_t tag);
  template <class F>
  void drain(udp::socket& s, F&& handle);
  bool inflate(Client& c, std::string_view in, std::string_view& text);

  boost::asio::io_context io_;
  udp::socket player_sock_, trainer_sock_, coach_sock_;
  std::vector<std::unique_ptr<Client>> clients_;
  int epoll_fd_ = -1;
  std::array<epoll_event, 64> events_{};
  DatagramOutbox outbox_;
  DatagramReader reader_{16, kMaxDatagram};
  std::vector<char> zbuf_, unzbuf_;  ///< compression buffers, grown once
  TextBuffer scratch_;               ///< shared-port replies
};

}  // namespace fullback::sim::server
