#include <fullback/sim/server/datagram_reader.h>

#include <cerrno>

namespace fullback::sim::server {

DatagramReader::DatagramReader(std::size_t batch, std::size_t max_size)
    : max_size_(max_size), buffers_(batch * max_size), sizes_(batch), from_(batch), iov_(batch), msgs_(batch) {}

std::size_t DatagramReader::read(int fd) {
  const std::size_t n = msgs_.size();
  for (std::size_t i = 0; i < n; ++i) {
    iov_[i] = iovec{buffers_.data() + i * max_size_, max_size_};
    msgs_[i] = mmsghdr{};
    msgs_[i].msg_hdr.msg_iov = &iov_[i];
    msgs_[i].msg_hdr.msg_iovlen = 1;
    msgs_[i].msg_hdr.msg_name = &from_[i];
    msgs_[i].msg_hdr.msg_namelen = sizeof(sockaddr_in);
  }
  int r;
  do {
    r = ::recvmmsg(fd, msgs_.data(), static_cast<unsigned>(n), MSG_DONTWAIT, nullptr);
  } while (r < 0 && errno == EINTR);
  if (r <= 0) return 0;
  for (int i = 0; i < r; ++i) {
    std::size_t len = msgs_[i].msg_len;
    // A datagram longer than the buffer is cut (MSG_TRUNC); keep what fits, as recvfrom did.
    if (len > max_size_) len = max_size_;
    sizes_[i] = len;
  }
  return static_cast<std::size_t>(r);
}

}  // namespace fullback::sim::server
