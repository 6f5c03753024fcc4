#include <fullback/sim/server/datagram_outbox.h>

#include <cerrno>
#include <cstring>

namespace fullback::sim::server {

namespace {
// Per sendmmsg call; a step queues ~3 datagrams per client, a connect burst ~25.
constexpr std::size_t kBatch = 64;
}  // namespace

DatagramOutbox::DatagramOutbox() {
  bytes_.reserve(1 << 16);
  entries_.reserve(256);
  sorted_.reserve(256);
  msgs_.resize(kBatch);
  iov_.resize(kBatch);
}

void DatagramOutbox::add(int fd, const void* data, std::size_t n) {
  const std::size_t at = bytes_.size();
  bytes_.resize(at + n);
  std::memcpy(bytes_.data() + at, data, n);
  entries_.push_back({fd, at, n});
}

void DatagramOutbox::flush() {
  if (entries_.empty()) return;
  // Group by socket, keeping each socket's order: a stable pass per distinct fd (a step has
  // ~25 sockets, so this quadratic pass is a few hundred comparisons and allocates nothing).
  sorted_.clear();
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const int fd = entries_[i].fd;
    if (fd < 0) continue;
    for (std::size_t j = i; j < entries_.size(); ++j)
      if (entries_[j].fd == fd) {
        sorted_.push_back(entries_[j]);
        if (j != i) entries_[j].fd = -1;  // taken
      }
    entries_[i].fd = -1;
  }
  std::size_t first = 0;
  while (first < sorted_.size()) {
    std::size_t end = first;
    while (end < sorted_.size() && sorted_[end].fd == sorted_[first].fd && end - first < kBatch) ++end;
    send_run(sorted_[first].fd, first, end - first);
    first = end;
  }
  entries_.clear();
  bytes_.clear();
}

void DatagramOutbox::send_run(int fd, std::size_t first, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    const Entry& e = sorted_[first + k];
    iov_[k] = iovec{bytes_.data() + e.offset, e.size};
    msgs_[k] = mmsghdr{};
    msgs_[k].msg_hdr.msg_iov = &iov_[k];
    msgs_[k].msg_hdr.msg_iovlen = 1;
  }
  std::size_t done = 0;
  int retries = 0;
  while (done < count) {
    const int r = ::sendmmsg(fd, msgs_.data() + done, static_cast<unsigned>(count - done), MSG_DONTWAIT);
    ++stats_.syscalls;
    if (r > 0) {
      done += static_cast<std::size_t>(r);
      stats_.datagrams += static_cast<std::uint64_t>(r);
      continue;
    }
    if (r < 0 && errno == EINTR) continue;
    // A connected UDP socket reports a peer's earlier ICMP "port unreachable" once, on the next
    // send, and that datagram is not sent: retry it once; otherwise drop it and go on.
    if (r < 0 && errno == ECONNREFUSED && retries++ == 0) continue;
    ++stats_.failed;
    ++done;
    retries = 0;
  }
}

}  // namespace fullback::sim::server
