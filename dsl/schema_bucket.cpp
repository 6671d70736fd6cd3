// The machine's sand tool: the body that digs and holds the world's sand (physics/sand).
//   bucket {
//     body = bucket  inner_from = (0, -0.88, -0.55) m  inner_to = (0.8, 0.88, 0.1) m  heaped_volume = 0.65 m^3
//     lift = [lift_left, lift_right]  boom = boom  carrier = carrier
//     weigh_window = 10..30 deg  weigh_rate = 10..30 deg/s
//   }
#include <fmt/format.h>

#include "dsl/dsl.h"

namespace hudsim::dsl {
namespace {

const Section bucket_section{
    "bucket",
    "The tool that digs and holds the world's sand. Its inner volume is a box in the body frame: the -z face is "
    "the floor, the -x face the back wall, the +-y faces the side walls; it is open towards +x (the mouth, the "
    "cutting edge is the floor's +x edge) and +z. The payload estimate is a loader scale: it reads the lift "
    "cylinders' pressures while the boom lifts steadily through a window of boom angles, less the same from an "
    "empty calibration lift through that window (physics/sand/sand_scale.h).",
    {
        prop("body", name(), "the bucket body").required(),
        prop("inner_from", vec(3, dims::length), "inner-volume corner with the smallest x, y, z (body frame)").required(),
        prop("inner_to", vec(3, dims::length), "inner-volume corner with the largest x, y, z (body frame)").required(),
        prop("heaped_volume", number(dims::volume).at_least(0.0), "rated heaped capacity (SAE J742)").defaults("0 m^3"),
        prop("lift", list_of(name()), "the lift cylinders (hydraulics) the payload estimate reads"),
        prop("boom", name(), "the boom's pivot joint (payload estimate)"),
        prop("carrier", name(), "the joint at the boom's tip that carries the tool (payload estimate)"),
        prop("weigh_window", range(dims::angle),
             "boom angles (the boom joint's coordinate) of the scale's weighing window: above the digging and the lift's "
             "start-up, below where a full-lever lift out of the pile stops (payload estimate)"),
        prop("weigh_rate", range(dims::angular_velocity),
             "boom rates of a steady weighing lift: around the full-lever lift rate, empty and loaded, so that the "
             "calibration and the weighings move the rods alike (payload estimate)"),
    }};

void lower_bucket(Block& root, MachineDesc& m) {
  Block b = root.child("bucket");
  if (!b.present()) return;
  BucketDesc& d = m.bucket;
  d.present = true;
  d.where = source_ref(b);
  d.body = b.text("body");
  auto lo = b.vector("inner_from"), hi = b.vector("inner_to");
  if (lo.size() == 3 && hi.size() == 3) {
    for (int i = 0; i < 3; ++i) d.inner_min[i] = lo[i], d.inner_max[i] = hi[i];
    if (!(hi[0] > lo[0] && hi[1] > lo[1] && hi[2] > lo[2]))
      b.error(b.where("inner_to"), "bucket: `inner_to` must exceed `inner_from` in x, y and z");
  }
  d.heaped_volume = b.number("heaped_volume");
  const double box = (d.inner_max[0] - d.inner_min[0]) * (d.inner_max[1] - d.inner_min[1]) * (d.inner_max[2] - d.inner_min[2]);
  if (d.heaped_volume > 2.0 * box && box > 0)
    b.error(b.where("heaped_volume"), fmt::format("bucket: a heaped volume of {:.3g} m^3 is more than twice the inner "
                                                  "box ({:.3g} m^3)", d.heaped_volume, box));
  if (b.has("lift")) d.lift_cylinders = b.names("lift");
  if (b.has("boom")) d.boom_joint = b.text("boom");
  if (b.has("carrier")) d.carrier_joint = b.text("carrier");
  if (b.has("weigh_window")) {
    const Interval w = b.range("weigh_window");
    d.weigh_from = w.lo, d.weigh_to = w.hi;
    if (!(w.hi > w.lo)) b.error(b.where("weigh_window"), "bucket: the weighing window is empty");
  }
  if (b.has("weigh_rate")) {
    const Interval r = b.range("weigh_rate");
    d.weigh_rate_lo = r.lo, d.weigh_rate_hi = r.hi;
    if (!(r.lo > 0.0 && r.hi > r.lo))
      b.error(b.where("weigh_rate"), "bucket: the weighing rate band must be positive (lifting) and not empty");
  }
  const int estimate = (d.lift_cylinders.empty() ? 0 : 1) + (d.boom_joint.empty() ? 0 : 1) + (d.carrier_joint.empty() ? 0 : 1) +
                       (b.has("weigh_window") ? 1 : 0) + (b.has("weigh_rate") ? 1 : 0);
  if (estimate != 0 && estimate != 5)
    b.error(b.range(), "bucket: the payload estimate needs all of `lift`, `boom`, `carrier`, `weigh_window` and "
                       "`weigh_rate`, or none of them")
        .help("e.g. `lift = [lift_left, lift_right]  boom = boom  carrier = carrier  weigh_window = 10..30 deg  "
              "weigh_rate = 10..30 deg/s`");
}

// Body, joint and cylinder names are checked by the machine assembly (physics/machine).
const bool registered = register_schema<MachineDesc>(
    "bucket", "The tool that digs and holds the world's sand.",
    {block("bucket", {}, bucket_section, "the sand tool (digging, payload, mass sensor)")}, &lower_bucket);

}  // namespace
}  // namespace hudsim::dsl
