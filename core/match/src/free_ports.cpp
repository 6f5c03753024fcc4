#include <fullback/match/free_ports.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace fullback::match {

namespace {

bool udp_port_free(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  a.sin_port = htons(static_cast<unsigned short>(port));
  const bool ok = ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

int find_free_port_triple(int first, unsigned seed, int span) {
  if (span <= 0 || first <= 0 || first + 10 * span + 2 > 65535) return -1;
  for (int k = 0; k < span; ++k) {
    const int port = first + 10 * static_cast<int>((seed + static_cast<unsigned>(k)) % static_cast<unsigned>(span));
    if (udp_port_free(port) && udp_port_free(port + 1) && udp_port_free(port + 2)) return port;
  }
  return -1;
}

}  // namespace fullback::match
