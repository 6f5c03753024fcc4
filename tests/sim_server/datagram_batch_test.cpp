// DatagramOutbox / DatagramReader over real loopback sockets: order per socket, grouping into
// one sendmmsg per socket, batch reads, sender addresses, dead peers.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <fullback/sim/server/datagram_outbox.h>
#include <fullback/sim/server/datagram_reader.h>

namespace fullback::sim::server {
namespace {

struct Udp {
  int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  Udp() {
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    socklen_t len = sizeof addr;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  }
  ~Udp() { ::close(fd); }
  void connect_to(const Udp& o) { ASSERT_EQ(::connect(fd, reinterpret_cast<const sockaddr*>(&o.addr), sizeof o.addr), 0); }
  bool wait_readable(int ms = 1000) const {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, ms) == 1;
  }
  std::vector<std::string> receive_all() const {
    std::vector<std::string> got;
    char buf[2048];
    while (wait_readable(200)) {
      const auto n = ::recv(fd, buf, sizeof buf, MSG_DONTWAIT);
      if (n < 0) break;
      got.emplace_back(buf, static_cast<std::size_t>(n));
    }
    return got;
  }
};

// Built with snprintf: GCC 12 warns falsely (-Wrestrict) on "literal" + std::to_string at -O3.
std::string numbered(const char* format, int i) {
  char b[64];
  std::snprintf(b, sizeof b, format, i);
  return b;
}

void add(DatagramOutbox& box, const Udp& s, const std::string& text) { box.add(s.fd, text.data(), text.size()); }

TEST(DatagramOutbox, SendsEachSocketsDatagramsInOrderWithOneCallPerSocket) {
  Udp a_server, b_server, a_client, b_client;
  a_server.connect_to(a_client);
  b_server.connect_to(b_client);
  DatagramOutbox box;
  // Interleaved as a server step queues them: sense_body for all, then see for all, then think.
  add(box, a_server, "(sense_body a)");
  add(box, b_server, "(sense_body b)");
  add(box, a_server, "(see a)");
  add(box, b_server, "(see b)");
  add(box, a_server, "(think)");
  EXPECT_EQ(box.pending(), 5u);
  box.flush();
  EXPECT_EQ(box.pending(), 0u);
  EXPECT_EQ(box.stats().syscalls, 2u);
  EXPECT_EQ(box.stats().datagrams, 5u);
  EXPECT_EQ(a_client.receive_all(), (std::vector<std::string>{"(sense_body a)", "(see a)", "(think)"}));
  EXPECT_EQ(b_client.receive_all(), (std::vector<std::string>{"(sense_body b)", "(see b)"}));
  box.flush();  // nothing queued: no call
  EXPECT_EQ(box.stats().syscalls, 2u);
}

TEST(DatagramOutbox, MoreThanOneBatchAndReuseAfterFlush) {
  Udp server, client;
  server.connect_to(client);
  DatagramOutbox box;
  for (int round = 0; round < 2; ++round) {
    for (int i = 0; i < 100; ++i) add(box, server, numbered("m%d", i));
    box.flush();
    const auto got = client.receive_all();
    ASSERT_EQ(got.size(), 100u) << "round " << round;
    for (int i = 0; i < 100; ++i) EXPECT_EQ(got[static_cast<std::size_t>(i)], numbered("m%d", i));
  }
  EXPECT_EQ(box.stats().datagrams, 200u);
  EXPECT_EQ(box.stats().failed, 0u);
}

TEST(DatagramOutbox, ADeadPeerCostsOnlyItsOwnDatagrams) {
  Udp live_server, live_client, dead_server;
  live_server.connect_to(live_client);
  {
    Udp gone;
    dead_server.connect_to(gone);
  }  // closed: the kernel answers with ICMP port unreachable
  DatagramOutbox box;
  for (int k = 0; k < 3; ++k) {
    add(box, dead_server, "lost");
    add(box, live_server, numbered("kept%d", k));
    box.flush();
  }
  EXPECT_EQ(live_client.receive_all(), (std::vector<std::string>{"kept0", "kept1", "kept2"}));
  // A closed fd is refused without a crash, too.
  add(box, Udp{}, "to a socket that is closed by now");
  box.flush();
  EXPECT_GE(box.stats().failed, 1u);
}

TEST(DatagramReader, ReadsAQueueInBatchesWithSenders) {
  Udp server, c1, c2;
  for (int i = 0; i < 20; ++i) {
    const Udp& from = i % 2 ? c2 : c1;
    const std::string text = numbered("(dash %d)", i);
    ASSERT_GT(::sendto(from.fd, text.data(), text.size(), 0, reinterpret_cast<const sockaddr*>(&server.addr),
                       sizeof server.addr), 0);
  }
  ASSERT_TRUE(server.wait_readable());
  DatagramReader reader(16, 64);
  std::vector<std::string> got;
  std::size_t n = reader.read(server.fd);
  EXPECT_EQ(n, 16u);
  for (std::size_t round = 0; n > 0; ++round) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = got.size();
      got.emplace_back(reader.datagram(i));
      EXPECT_EQ(reader.from(i).sin_port, (k % 2 ? c2 : c1).addr.sin_port) << k;
    }
    n = reader.read(server.fd);
  }
  ASSERT_EQ(got.size(), 20u);
  EXPECT_EQ(got[0], "(dash 0)");
  EXPECT_EQ(got[19], "(dash 19)");
  EXPECT_EQ(reader.read(server.fd), 0u);  // empty queue: 0, no error escapes
}

TEST(DatagramReader, CutsADatagramLongerThanItsBuffer) {
  Udp server, client;
  const std::string big(100, 'x');
  ::sendto(client.fd, big.data(), big.size(), 0, reinterpret_cast<const sockaddr*>(&server.addr), sizeof server.addr);
  ASSERT_TRUE(server.wait_readable());
  DatagramReader reader(4, 32);
  ASSERT_EQ(reader.read(server.fd), 1u);
  EXPECT_EQ(reader.datagram(0), std::string(32, 'x'));
}

}  // namespace
}  // namespace fullback::sim::server
