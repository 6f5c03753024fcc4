#include "transport.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace fullback::sim::server {

namespace asio = boost::asio;

namespace {
// epoll tags: the shared ports, then kFirstClientTag + the client's index.
constexpr std::uint64_t kFirstClientTag = 3;
}  // namespace

Transport::Transport()
    : player_sock_(io_), trainer_sock_(io_), coach_sock_(io_), epoll_fd_(::epoll_create1(EPOLL_CLOEXEC)) {}

Transport::~Transport() {
  if (epoll_fd_ >= 0) ::close(epoll_fd_);
}

udp::socket& Transport::shared(SharedPort p) {
  return p == SharedPort::Player ? player_sock_ : p == SharedPort::Trainer ? trainer_sock_ : coach_sock_;
}

std::uint16_t Transport::port(SharedPort p) const {
  const udp::socket& s = p == SharedPort::Player ? player_sock_ : p == SharedPort::Trainer ? trainer_sock_ : coach_sock_;
  return s.local_endpoint().port();
}

bool Transport::open(const std::string& host, int player_port, int trainer_port, int coach_port, std::string& error) {
  boost::system::error_code ec;
  const auto addr = asio::ip::make_address(host, ec);
  if (ec) { error = "bad --host address '" + host + "'"; return false; }
  const std::pair<SharedPort, int> ports[] = {
      {SharedPort::Player, player_port}, {SharedPort::Trainer, trainer_port}, {SharedPort::Coach, coach_port}};
  for (const auto& [which, port] : ports) {
    udp::socket& s = shared(which);
    s.open(udp::v4(), ec);
    if (!ec) s.bind(udp::endpoint(addr, static_cast<unsigned short>(port)), ec);
    if (!ec) s.non_blocking(true, ec);
    if (ec) { error = "cannot bind UDP port " + std::to_string(port) + ": " + ec.message(); return false; }
  }
  if (epoll_fd_ < 0) { error = std::string("cannot create an epoll set: ") + std::strerror(errno); return false; }
  watch(player_sock_.native_handle(), static_cast<std::uint64_t>(SharedPort::Player));
  watch(trainer_sock_.native_handle(), static_cast<std::uint64_t>(SharedPort::Trainer));
  watch(coach_sock_.native_handle(), static_cast<std::uint64_t>(SharedPort::Coach));
  return true;
}

Client* Transport::add_client(ClientKind kind, const udp::endpoint& peer) {
  auto c = std::make_unique<Client>(io_, kind);
  boost::system::error_code ec;
  c->sock.open(udp::v4(), ec);
  if (!ec) c->sock.bind(udp::endpoint(player_sock_.local_endpoint().address(), 0), ec);
  if (!ec) c->sock.non_blocking(true, ec);
  // Connected: the kernel keeps the route, sends need no address, and only the peer's
  // datagrams reach this socket.
  if (!ec) c->sock.connect(peer, ec);
  if (ec) return nullptr;
  c->peer = peer;
  watch(c->sock.native_handle(), kFirstClientTag + clients_.size());
  clients_.push_back(std::move(c));
  return clients_.back().get();
}

bool Transport::registered(const udp::endpoint& peer) const {
  return std::any_of(clients_.begin(), clients_.end(), [&](const auto& c) { return c->alive && c->peer == peer; });
}

void Transport::send(Client& c, TextBuffer& b) {
  if (!c.alive) return;
  b.put_nul();
  if (c.compression < 0) {
    outbox_.add(c.sock.native_handle(), b.data(), b.size());
    return;
  }
  // Compressed: every datagram is its own zlib stream, sync-flushed, NUL included.
  z_stream z{};
  if (deflateInit(&z, c.compression) != Z_OK) return;
  zbuf_.resize(deflateBound(&z, b.size()) + 16);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(b.data()));
  z.avail_in = static_cast<uInt>(b.size());
  z.next_out = reinterpret_cast<Bytef*>(zbuf_.data());
  z.avail_out = static_cast<uInt>(zbuf_.size());
  const int r = deflate(&z, Z_SYNC_FLUSH);
  const std::size_t n = zbuf_.size() - z.avail_out;
  deflateEnd(&z);
  if (r == Z_OK) outbox_.add(c.sock.native_handle(), zbuf_.data(), n);
}

void Transport::reply_shared(SharedPort p, const udp::endpoint& to, std::string_view text) {
  scratch_.clear();
  scratch_.put(text).put_nul();
  boost::system::error_code ec;
  shared(p).send_to(asio::buffer(scratch_.data(), scratch_.size()), to, 0, ec);
}

bool Transport::start_compression(Client& c, int level) {
  if (!c.inflater) {
    auto* z = new z_stream{};
    if (inflateInit(z) != Z_OK) { delete z; return false; }
    c.inflater.reset(z);
  }
  c.compression = level;
  return true;
}

// The client's datagrams after (compression N) are one continuous zlib stream.
bool Transport::inflate(Client& c, std::string_view in, std::string_view& text) {
  z_stream* z = c.inflater.get();
  unzbuf_.resize(kMaxDatagram * 4);
  z->next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z->avail_in = static_cast<uInt>(in.size());
  z->next_out = reinterpret_cast<Bytef*>(unzbuf_.data());
  z->avail_out = static_cast<uInt>(unzbuf_.size());
  const int r = ::inflate(z, Z_SYNC_FLUSH);
  if (r != Z_OK && r != Z_STREAM_END && r != Z_BUF_ERROR) return false;
  text = std::string_view(unzbuf_.data(), unzbuf_.size() - z->avail_out);
  return true;
}

// One epoll set for the life of the server, so a wait costs what is ready, not what is open.
void Transport::watch(int fd, std::uint64_t tag) {
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.u64 = tag;
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, fd, &ev);
}

// Handles what the socket holds now: one recvmmsg per batch, no trailing EAGAIN call.
template <class F>
void Transport::drain(udp::socket& s, F&& handle) {
  for (int round = 0; round < 16; ++round) {
    const std::size_t n = reader_.read(s.native_handle());
    for (std::size_t i = 0; i < n; ++i) {
      udp::endpoint from;
      std::memcpy(from.data(), &reader_.from(i), sizeof(sockaddr_in));
      from.resize(sizeof(sockaddr_in));
      handle(reader_.datagram(i), from);
    }
    if (n < reader_.batch()) return;
  }
}

void Transport::poll(int timeout_ms, DatagramHandler& handler) {
  outbox_.flush();
  const int r = ::epoll_wait(epoll_fd_, events_.data(), static_cast<int>(events_.size()), std::max(0, timeout_ms));
  for (int k = 0; k < r; ++k) {
    const std::uint64_t tag = events_[static_cast<std::size_t>(k)].data.u64;
    if (tag < kFirstClientTag) {
      const auto port = static_cast<SharedPort>(tag);
      drain(shared(port), [&](std::string_view d, const udp::endpoint& from) { handler.on_shared_port(port, d, from); });
      continue;
    }
    if (tag - kFirstClientTag >= clients_.size()) continue;
    Client* c = clients_[tag - kFirstClientTag].get();
    if (!c->alive) {  // gone (bye, reconnected elsewhere): stop watching, drop what it sent
      ::epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, c->sock.native_handle(), nullptr);
      continue;
    }
    drain(c->sock, [&](std::string_view d, const udp::endpoint&) {
      if (!c->alive) return;
      if (c->compression >= 0 && c->inflater) {
        std::string_view text;
        if (!inflate(*c, d, text)) return;  // a broken stream: ignored like garbage
        d = text;
      }
      handler.on_client(*c, d);
    });
  }
  outbox_.flush();  // replies go out before the loop waits or steps again
}

}  // namespace fullback::sim::server
