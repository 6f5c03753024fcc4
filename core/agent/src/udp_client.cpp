#include <fullback/agent/udp_client.h>

#include <poll.h>

#include <chrono>
#include <csignal>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/signal_set.hpp>

namespace fullback::agent {

namespace asio = boost::asio;
using udp = asio::ip::udp;

struct UdpClient::Impl {
  asio::io_context io;
  udp::socket socket{io};
  udp::endpoint peer;
  udp::endpoint last_from;
  std::unique_ptr<asio::signal_set> signals;
  bool stop = false;
  int stop_signal = 0;
  std::string error;

  void arm_signals() {
    signals->async_wait([this](const boost::system::error_code& ec, int sig) {
      if (ec) return;
      stop = true;
      stop_signal = sig;
      arm_signals();
    });
  }
};

UdpClient::UdpClient() : impl_(std::make_unique<Impl>()) {}
UdpClient::~UdpClient() = default;

std::string UdpClient::open(const std::string& host, int port) {
  boost::system::error_code ec;
  udp::resolver resolver(impl_->io);
  const auto results = resolver.resolve(udp::v4(), host, std::to_string(port), ec);
  if (ec || results.empty()) return "cannot resolve server host '" + host + "': " + ec.message();
  impl_->peer = *results.begin();
  impl_->socket.open(udp::v4(), ec);
  if (!ec) impl_->socket.bind(udp::endpoint(udp::v4(), 0), ec);
  if (!ec) impl_->socket.non_blocking(true, ec);
  if (ec) return "cannot open a UDP socket: " + ec.message();
  return {};
}

void UdpClient::watch_signals() {
  if (impl_->signals) return;
  impl_->signals = std::make_unique<asio::signal_set>(impl_->io, SIGINT, SIGTERM);
  impl_->arm_signals();
}

bool UdpClient::send(std::string_view text) {
  // One datagram: the text and its NUL terminator (docs/protocol.md §1).
  std::array<asio::const_buffer, 2> parts{asio::buffer(text.data(), text.size()), asio::buffer("\0", 1)};
  boost::system::error_code ec;
  impl_->socket.send_to(parts, impl_->peer, 0, ec);
  if (ec) impl_->error = ec.message();
  return !ec;
}

UdpClient::Recv UdpClient::receive(std::span<char> buf, std::size_t& size, double timeout_ms) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::microseconds(static_cast<long long>(timeout_ms * 1000.0));
  size = 0;
  if (buf.size() < 2) return Recv::Error;
  for (;;) {
    impl_->io.restart();
    impl_->io.poll();  // deliver pending signals
    if (impl_->stop) return Recv::Stopped;
    boost::system::error_code ec;
    std::size_t n = impl_->socket.receive_from(asio::buffer(buf.data(), buf.size() - 1), impl_->last_from, 0, ec);
    if (!ec) {
      while (n > 0 && buf[n - 1] == '\0') --n;
      buf[n] = '\0';
      size = n;
      return Recv::Message;
    }
    if (ec != asio::error::would_block && ec != asio::error::try_again && ec != asio::error::connection_refused) {
      impl_->error = ec.message();
      return Recv::Error;
    }
    const auto now = clock::now();
    if (now >= deadline) return Recv::Timeout;
    // A plain poll(2): an Asio async_wait would allocate its operation now and then, and the
    // loop must not allocate once warm. A signal interrupts poll (EINTR); the top of the loop
    // then delivers it through io.poll().
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - now).count();
    pollfd p{impl_->socket.native_handle(), POLLIN, 0};
    ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
  }
}

void UdpClient::follow_last_sender() { impl_->peer = impl_->last_from; }
int UdpClient::peer_port() const { return impl_->peer.port(); }
int UdpClient::last_sender_port() const { return impl_->last_from.port(); }
int UdpClient::local_port() const {
  boost::system::error_code ec;
  const auto ep = impl_->socket.local_endpoint(ec);
  return ec ? 0 : ep.port();
}
bool UdpClient::stop_requested() const { return impl_->stop; }
int UdpClient::stop_signal() const { return impl_->stop_signal; }
std::string UdpClient::last_error() const { return impl_->error; }

}  // namespace fullback::agent
