#pragma once
// Datagrams queued during one pass of the server loop and sent together: one sendmmsg(2) per
// socket instead of one sendto(2) per message. A step sends each player its sense_body, see,
// hear lines and (synch mode) think; batching them cuts the server's system calls by ~3x and,
// with them, the wake-up/preemption points that dominate a server's CPU time on loopback.
// Order is kept per socket, which is all UDP promises anyway. Storage grows to the largest
// step once and is then reused: no allocation per step once warm.
#include <sys/socket.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fullback::sim::server {

class DatagramOutbox {
 public:
  struct Stats {
    std::uint64_t datagrams = 0;   ///< handed to the kernel
    std::uint64_t syscalls = 0;    ///< sendmmsg calls
    std::uint64_t failed = 0;      ///< datagrams the kernel refused (dead peer, full buffer)
  };

  DatagramOutbox();

  /// Queues `n` bytes for `fd`, a socket connected to its peer (no address per datagram).
  void add(int fd, const void* data, std::size_t n);
  /// Sends everything queued, grouped by socket in first-queued order, then empties the queue.
  void flush();

  std::size_t pending() const { return entries_.size(); }
  const Stats& stats() const { return stats_; }

 private:
  struct Entry {
    int fd;
    std::size_t offset, size;
  };
  void send_run(int fd, std::size_t first, std::size_t count);

  std::vector<char> bytes_;
  std::vector<Entry> entries_, sorted_;
  std::vector<mmsghdr> msgs_;
  std::vector<iovec> iov_;
  Stats stats_;
};

}  // namespace fullback::sim::server
