// The motion platform's link: one UDP datagram per set-point, 40 bytes, little-endian:
//   offset  type      field
//    0      char[4]   magic "HSMP" (hudsim motion platform)
//    4      uint32    format version (1)
//    8      uint64    sequence number (0, 1, 2, ... within a session; a restart continues it)
//   16      float64   simulated time, s
//   24      float32   roll set-point, rad (right side down positive)
//   28      float32   pitch set-point, rad (nose up positive)
//   32      float32   roll rate, rad/s
//   36      float32   pitch rate, rad/s
// Sending never blocks (MSG_DONTWAIT): a platform that is off or slow loses datagrams, the physics
// thread never waits for it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "tools/play/play_washout.h"

namespace hudsim::play {

inline constexpr std::size_t kMotionDatagramSize = 40;
using MotionDatagram = std::array<std::uint8_t, kMotionDatagramSize>;

struct MotionPacket {
  std::uint64_t sequence = 0;
  double time = 0.0;
  MotionSetpoint setpoint;
};

MotionDatagram encode_motion(const MotionPacket& p);
// Nothing for a datagram of another size, magic or version.
std::optional<MotionPacket> decode_motion(const std::uint8_t* data, std::size_t size);

class MotionLink {
 public:
  // Throws std::runtime_error when the socket cannot be made or the address is not IPv4.
  MotionLink(const std::string& host, int port);
  ~MotionLink();
  MotionLink(const MotionLink&) = delete;
  MotionLink& operator=(const MotionLink&) = delete;
  // Sends one set-point; false when the datagram could not be sent (counted, never waited for).
  bool send(double time, const MotionSetpoint& s);
  std::uint64_t sent() const { return sequence_; }
  std::uint64_t dropped() const { return dropped_; }

 private:
  int fd_ = -1;
  std::array<std::uint8_t, 16> address_{};  // sockaddr_in
  std::uint64_t sequence_ = 0, dropped_ = 0;
};

}  // namespace hudsim::play
