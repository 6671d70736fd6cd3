#include "tools/scene_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace hudsim::tools {

scene::CameraKind camera_from_name(const std::string& name) {
  if (auto k = scene::parse_camera(name)) return *k;
  throw SceneUnavailable(fmt::format("--camera: unknown camera '{}' (the cameras: {})", name, scene::kCameraNames));
}

cv::Size parse_frame_size(const std::string& text, const char* option) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw SceneUnavailable(fmt::format("{}: expected WxH between 16x16 and 8192x8192, got '{}'", option, text));
  return {w, h};
}

namespace {

int body_index(const dsl::MachineDesc& m, const std::string& name) {
  for (std::size_t i = 0; i < m.mechanism.bodies.size(); ++i)
    if (m.mechanism.bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string resolve(const std::string& file, const std::string& source_file) {
  std::filesystem::path p = file;
  if (p.is_relative() && !std::filesystem::exists(p) && !source_file.empty())
    p = std::filesystem::path(source_file).parent_path() / p;
  return p.string();
}

}  // namespace

scene::SceneDesc make_scene_desc(const JobContent& content, const physics::MachinePlugin& plugin) {
  const dsl::MachineDesc& m = content.machine;
  const dsl::WorldDesc& w = content.world;
  scene::SceneDesc d;
  // The machine's visuals, each mesh file read once per visual (a handful of small files).
  for (const dsl::VisualDesc& v : m.contact.visuals) {
    const auto md = std::find_if(m.contact.meshes.begin(), m.contact.meshes.end(),
                                 [&](const dsl::MeshDesc& x) { return x.name == v.mesh; });
    if (md == m.contact.meshes.end()) throw SceneUnavailable(fmt::format("{}: visual of '{}': unknown mesh '{}'", m.source_file, v.body, v.mesh));
    const int body = body_index(m, v.body);
    if (body < 0) throw SceneUnavailable(fmt::format("{}: visual: unknown body '{}'", m.source_file, v.body));
    scene::MeshPlacement pl;
    pl.scale = md->scale;
    pl.up_axis = md->up_axis;
    pl.p_BV = v.p_BV;
    pl.q_BV = v.q_BV;
    try {
      d.meshes.push_back(scene::load_scene_mesh(resolve(md->file, m.source_file), body, pl));
    } catch (const scene::SceneMeshError& e) {
      throw SceneUnavailable(fmt::format("scene: mesh '{}' of body '{}': {}", v.mesh, v.body, e.what()));
    }
  }
  d.cabin_body = body_index(m, "cabin");
  // The chassis: the child of the floating joint (the machine's root body), else the first body.
  d.chassis_body = 0;
  for (const auto& j : m.mechanism.joints)
    if (j.type == dsl::JointType::kFloating) d.chassis_body = std::max(0, body_index(m, j.child));

  // The rigid ground, 1 m apart over the world's ground (centred on the origin).
  const physics::Machine& machine = plugin.machine();
  const double gx = w.ground.size_x, gy = w.ground.size_y;
  d.ground.dx = 1.0;
  d.ground.nx = static_cast<int>(std::ceil(gx)) + 1;
  d.ground.ny = static_cast<int>(std::ceil(gy)) + 1;
  d.ground.x0 = -0.5 * (d.ground.nx - 1), d.ground.y0 = -0.5 * (d.ground.ny - 1);
  d.ground.height.resize(static_cast<std::size_t>(d.ground.nx) * d.ground.ny);
  for (int j = 0; j < d.ground.ny; ++j)
    for (int i = 0; i < d.ground.nx; ++i)
      d.ground.height[static_cast<std::size_t>(j) * d.ground.nx + i] =
          machine.terrain ? static_cast<float>(machine.terrain->height(d.ground.x0 + i, d.ground.y0 + j)) : 0.0f;

  // The sand field's rigid base at its cell centres.
  double map[4] = {-4.0, -4.0, 4.0, 4.0};  // the start and the work area: the top camera's map
  if (machine.sand) {
    const auto& sm = machine.sand->model();
    d.sand_base.nx = sm.nx, d.sand_base.ny = sm.ny;
    d.sand_base.x0 = sm.x0 + 0.5 * sm.cell, d.sand_base.y0 = sm.y0 + 0.5 * sm.cell, d.sand_base.dx = sm.cell;
    d.sand_base.height.assign(sm.base.begin(), sm.base.end());
    d.particle_radius = sm.radius;
    d.particle_cap = sm.particle_cap;
    map[0] = std::min(map[0], sm.x0), map[1] = std::min(map[1], sm.y0);
    map[2] = std::max(map[2], sm.x0 + sm.nx * sm.cell), map[3] = std::max(map[3], sm.y0 + sm.ny * sm.cell);
  }
  for (const auto& z : w.zones) {
    d.marks.push_back({scene::GroundMark::Kind::kZone, z.x - 0.5 * z.size_x, z.y - 0.5 * z.size_y, z.x + 0.5 * z.size_x,
                       z.y + 0.5 * z.size_y});
    map[0] = std::min(map[0], z.x - z.size_x), map[1] = std::min(map[1], z.y - z.size_y);
    map[2] = std::max(map[2], z.x + z.size_x), map[3] = std::max(map[3], z.y + z.size_y);
  }
  for (const auto& p : w.sand.piles)
    d.marks.push_back({scene::GroundMark::Kind::kPile, p.x - 0.5 * p.size_x, p.y - 0.5 * p.size_y, p.x + 0.5 * p.size_x,
                       p.y + 0.5 * p.size_y});
  d.map_area = {map[0], map[1], map[2], map[3]};
  return d;
}

void SceneFrameReader::read(const physics::MachinePlugin& plugin, double t) {
  plugin.poses(poses_);
  body_poses_.resize(poses_.size());
  for (std::size_t i = 0; i < poses_.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      if (k < 3) body_poses_[i].p[k] = poses_[i].position[k];
      body_poses_[i].q[k] = poses_[i].orientation[k];
    }
  frame_.poses = body_poses_;
  frame_.time = t;
  const auto& sand = plugin.machine().sand;
  if (!sand) return;
  const auto& m = sand->model();
  const auto& f = sand->field();
  sand_.resize(m.cells());
  const double inv = 1.0 / m.quanta_per_m;
  for (std::size_t c = 0; c < sand_.size(); ++c) sand_[c] = static_cast<float>(m.base[c] + f.q[c] * inv);
  const auto& p = sand->particles();
  particles_.resize(3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) particles_[3 * i + k] = static_cast<float>(p.p[i][k]);
  frame_.sand_height = sand_;
  frame_.particles = particles_;
}

SceneRecorder::SceneRecorder(const JobContent& content, const physics::MachinePlugin& plugin, SceneOutputOptions options)
    : plugin_(plugin), options_(std::move(options)), camera_(camera_from_name(options_.camera)) {
  std::string why;
  context_ = scene::GlContext::create_headless(why);
  if (!context_) throw SceneUnavailable("the scene view needs OpenGL 3.3: " + why);
  desc_ = make_scene_desc(content, plugin);
  camera_.set_map_area(desc_.map_area[0], desc_.map_area[1], desc_.map_area[2], desc_.map_area[3]);
  try {
    renderer_ = std::make_unique<scene::SceneRenderer>(desc_, options_.size, options_.render);
  } catch (const std::exception& e) {
    throw SceneUnavailable(fmt::format("the scene view cannot start on {}: {}", context_->renderer(), e.what()));
  }
  hud_area_ = scene::hud_area_in_view(content.hud.viewing, options_.size);
  if (!options_.frames.empty()) std::filesystem::create_directories(options_.frames);
  if (!options_.video.empty()) {
    const auto parent = std::filesystem::path(options_.video).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    video_.open(options_.video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), options_.rate, options_.size, true);
    if (!video_.isOpened())
      throw SceneUnavailable(fmt::format("--video: cannot write '{}' (MJPG in an .avi file is what OpenCV writes here)", options_.video));
  }
  png_params_ = {cv::IMWRITE_PNG_COMPRESSION, 1};
}

SceneRecorder::~SceneRecorder() {
  if (video_.isOpened()) video_.release();
  renderer_.reset();  // its GL objects go before the context
}

void SceneRecorder::capture(double t, double dt, const cv::Mat& hud_layer) {
  const auto began = std::chrono::steady_clock::now();
  reader_.read(plugin_, t);
  const scene::SceneFrame& frame = reader_.frame();
  renderer_->trace_path(frame);
  camera_.update(desc_, frame, dt);
  const cv::Mat& image = renderer_->render(frame, camera_);
  const auto compose_began = std::chrono::steady_clock::now();
  image.copyTo(composed_);
  scene::compose_view(composed_, hud_layer, hud_area_);
  const auto done = std::chrono::steady_clock::now();
  compose_ms_ = std::chrono::duration<double, std::milli>(done - compose_began).count();
  ms_ += std::chrono::duration<double, std::milli>(done - began).count();
  if (!options_.frames.empty()) {
    const std::string name = (std::filesystem::path(options_.frames) / fmt::format("frame_{:05d}.png", frames_)).string();
    if (!cv::imwrite(name, composed_, png_params_)) throw std::runtime_error(fmt::format("cannot write '{}'", name));
  }
  if (video_.isOpened()) video_.write(composed_);
  ++frames_;
}

}  // namespace hudsim::tools
