// The motion platform's datagrams: the documented 40-byte layout round-trips, and datagrams sent by
// MotionLink arrive on a loopback socket in order with their sequence numbers and values.
#include "tools/play/play_motion_link.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>

using namespace hudsim::play;

TEST(MotionLink, TheDatagramLayoutIsTheDocumentedOne) {
  MotionPacket p;
  p.sequence = 0x0102030405060708ull;
  p.time = 12.5;
  p.setpoint = {0.125, -0.25, 0.5, -1.0};
  const MotionDatagram d = encode_motion(p);
  EXPECT_EQ(std::memcmp(d.data(), "HSMP", 4), 0);
  EXPECT_EQ(d[4], 1);  // version 1, little-endian
  EXPECT_EQ(d[8], 0x08);
  EXPECT_EQ(d[15], 0x01);
  float roll;
  std::memcpy(&roll, d.data() + 24, 4);
  EXPECT_EQ(roll, 0.125f);
  const auto back = decode_motion(d.data(), d.size());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->sequence, p.sequence);
  EXPECT_EQ(back->time, 12.5);
  EXPECT_EQ(back->setpoint.pitch, -0.25);
  EXPECT_EQ(back->setpoint.pitch_rate, -1.0);
  EXPECT_FALSE(decode_motion(d.data(), 39));
  MotionDatagram bad = d;
  bad[0] = 'X';
  EXPECT_FALSE(decode_motion(bad.data(), bad.size()));
}

TEST(MotionLink, DatagramsArriveOnLoopback) {
  const int rx = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(rx, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;  // any free port
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ASSERT_EQ(::getsockname(rx, reinterpret_cast<sockaddr*>(&a), &len), 0);
  const int port = ntohs(a.sin_port);
  {
    MotionLink link("127.0.0.1", port);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(link.send(0.01 * i, {0.01 * i, -0.02 * i, 0.0, 0.0}));
    EXPECT_EQ(link.sent(), 3u);
    EXPECT_EQ(link.dropped(), 0u);
  }
  for (int i = 0; i < 3; ++i) {
    pollfd pfd{rx, POLLIN, 0};
    ASSERT_EQ(::poll(&pfd, 1, 5000), 1) << "datagram " << i << " did not arrive";
    std::uint8_t buf[64];
    const ssize_t n = ::recv(rx, buf, sizeof buf, 0);
    ASSERT_EQ(n, 40);
    const auto p = decode_motion(buf, static_cast<std::size_t>(n));
    ASSERT_TRUE(p);
    EXPECT_EQ(p->sequence, static_cast<std::uint64_t>(i));
    EXPECT_DOUBLE_EQ(p->time, 0.01 * i);
    EXPECT_FLOAT_EQ(static_cast<float>(p->setpoint.roll), static_cast<float>(0.01 * i));
    EXPECT_FLOAT_EQ(static_cast<float>(p->setpoint.pitch), static_cast<float>(-0.02 * i));
  }
  ::close(rx);
}

TEST(MotionLink, ABadAddressIsRefused) {
  EXPECT_THROW(MotionLink("localhost", 9750), std::runtime_error);
  EXPECT_THROW(MotionLink("127.0.0.1", 0), std::runtime_error);
}
