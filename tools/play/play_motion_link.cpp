#include "tools/play/play_motion_link.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <stdexcept>

namespace hudsim::play {

namespace {
static_assert(std::endian::native == std::endian::little, "the datagram is written in the host's order");
constexpr char kMagic[4] = {'H', 'S', 'M', 'P'};
constexpr std::uint32_t kVersion = 1;
template <class T>
void put(MotionDatagram& d, std::size_t at, T v) {
  std::memcpy(d.data() + at, &v, sizeof v);
}
template <class T>
T get(const std::uint8_t* data, std::size_t at) {
  T v;
  std::memcpy(&v, data + at, sizeof v);
  return v;
}
}  // namespace

MotionDatagram encode_motion(const MotionPacket& p) {
  MotionDatagram d{};
  std::memcpy(d.data(), kMagic, 4);
  put(d, 4, kVersion);
  put(d, 8, p.sequence);
  put(d, 16, p.time);
  put(d, 24, static_cast<float>(p.setpoint.roll));
  put(d, 28, static_cast<float>(p.setpoint.pitch));
  put(d, 32, static_cast<float>(p.setpoint.roll_rate));
  put(d, 36, static_cast<float>(p.setpoint.pitch_rate));
  return d;
}

std::optional<MotionPacket> decode_motion(const std::uint8_t* data, std::size_t size) {
  if (size != kMotionDatagramSize || std::memcmp(data, kMagic, 4) != 0 || get<std::uint32_t>(data, 4) != kVersion)
    return std::nullopt;
  MotionPacket p;
  p.sequence = get<std::uint64_t>(data, 8);
  p.time = get<double>(data, 16);
  p.setpoint.roll = get<float>(data, 24);
  p.setpoint.pitch = get<float>(data, 28);
  p.setpoint.roll_rate = get<float>(data, 32);
  p.setpoint.pitch_rate = get<float>(data, 36);
  return p;
}

MotionLink::MotionLink(const std::string& host, int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (port < 1 || port > 65535 || inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1)
    throw std::runtime_error(fmt::format("motion platform: '{}:{}' is not an IPv4 address and port", host, port));
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(fmt::format("motion platform: cannot open a UDP socket: {}", std::strerror(errno)));
  static_assert(sizeof(sockaddr_in) == 16);
  std::memcpy(address_.data(), &a, sizeof a);
}

MotionLink::~MotionLink() {
  if (fd_ >= 0) ::close(fd_);
}

bool MotionLink::send(double time, const MotionSetpoint& s) {
  const MotionDatagram d = encode_motion({sequence_++, time, s});
  const ssize_t n = ::sendto(fd_, d.data(), d.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(address_.data()),
                             sizeof(sockaddr_in));
  if (n != static_cast<ssize_t>(d.size())) {
    ++dropped_;
    return false;
  }
  return true;
}

}  // namespace hudsim::play
