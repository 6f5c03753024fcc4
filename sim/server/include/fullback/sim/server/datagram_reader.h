#pragma once
// Reads what a readable socket holds in one recvmmsg(2) instead of a recvfrom(2) per datagram
// plus a final one that fails with EAGAIN (which would double the receive calls). Buffers
// are allocated once.
#include <netinet/in.h>
#include <sys/socket.h>

#include <cstddef>
#include <string_view>
#include <vector>

namespace fullback::sim::server {

class DatagramReader {
 public:
  /// `batch` datagrams of up to `max_size` bytes per read().
  DatagramReader(std::size_t batch, std::size_t max_size);

  /// Non-blocking: the datagrams now queued on `fd` (up to the batch size); 0 if none or on
  /// error. Valid until the next read().
  std::size_t read(int fd);

  std::string_view datagram(std::size_t i) const { return {buffers_.data() + i * max_size_, sizes_[i]}; }
  /// The sender's IPv4 address (for the shared ports, where clients are told apart by it).
  const sockaddr_in& from(std::size_t i) const { return from_[i]; }
  std::size_t batch() const { return msgs_.size(); }

 private:
  std::size_t max_size_;
  std::vector<char> buffers_;
  std::vector<std::size_t> sizes_;
  std::vector<sockaddr_in> from_;
  std::vector<iovec> iov_;
  std::vector<mmsghdr> msgs_;
};

}  // namespace fullback::sim::server
