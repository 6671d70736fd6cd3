// A plain 3-vector of doubles for the inner loops of the recursions. GCC keeps these in registers,
// whereas small Eigen Vec3 temporaries often go through the stack with element stores followed by
// packet loads, which stall store-to-load forwarding (measured in the velocity pass and the
// articulated-body recursion: a large part of their time).
#pragma once

namespace hudsim::physics::v3 {

struct V3 {
  double x, y, z;
};
inline V3 load(const double* a) { return V3{a[0], a[1], a[2]}; }
inline void store(V3 a, double* out) {
  out[0] = a.x;
  out[1] = a.y;
  out[2] = a.z;
}
inline V3 operator+(V3 a, V3 b) { return V3{a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return V3{a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, V3 a) { return V3{s * a.x, s * a.y, s * a.z}; }
inline V3 cross(V3 a, V3 b) { return V3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

}  // namespace hudsim::physics::v3
