#include "hud/scene/scene_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hud/scene/scene_gl.h"
#include "hud/scene/scene_mesh_winding.h"
#include "hud/scene/scene_shaders.h"
#include "hud/scene/scene_terrain_mesh.h"

namespace hudsim::scene {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

Eigen::Matrix4f model_of(const BodyPose& p) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<3, 3>(0, 0) =
      Eigen::Quaterniond(p.q[0], p.q[1], p.q[2], p.q[3]).normalized().toRotationMatrix().cast<float>();
  m(0, 3) = static_cast<float>(p.p[0]), m(1, 3) = static_cast<float>(p.p[1]), m(2, 3) = static_cast<float>(p.p[2]);
  return m;
}

// A unit sphere: an octahedron subdivided once (32 triangles), vertices pushed to the sphere.
std::vector<float> unit_sphere() {
  const Eigen::Vector3f v[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::vector<float> out;
  auto put = [&](const Eigen::Vector3f& p) {
    const Eigen::Vector3f n = p.normalized();
    out.insert(out.end(), {n.x(), n.y(), n.z()});
  };
  for (const auto& f : faces) {
    const Eigen::Vector3f a = v[f[0]], b = v[f[1]], c = v[f[2]];
    const Eigen::Vector3f ab = (a + b) * 0.5f, bc = (b + c) * 0.5f, ca = (c + a) * 0.5f;
    const Eigen::Vector3f tri[4][3] = {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}};
    for (const auto& t : tri)
      for (const auto& p : t) put(p);
  }
  return out;
}

}  // namespace

struct SceneRenderer::Impl {
  struct MeshBuffer {
    int body = -1;
    GLuint vao = 0, vbo = 0;
    GLsizei count = 0;
    bool closed = false;  // wound counter-clockwise from outside: drawn with its back faces culled
  };
  SceneOptions options;
  cv::Size size;
  std::vector<MeshBuffer> meshes;
  std::vector<GroundMark> marks;
  int chassis_body = -1;
  float particle_radius = 0.06f;
  int particle_cap = 0;
  double map[4] = {0, 0, 0, 0};

  GLuint mesh_prog = 0, depth_prog = 0, terrain_prog = 0, particle_prog = 0, sky_prog = 0, flat_prog = 0;
  std::unique_ptr<TerrainMesh> ground, sand;
  GLuint sphere_vbo = 0, instance_vbo = 0, particle_vao = 0, sky_vao = 0;
  GLsizei sphere_count = 0;
  GLuint path_vao = 0, path_vbo = 0;
  std::vector<float> path;  // (2 n x 3) ribbon vertices
  std::size_t path_capacity = 0, path_uploaded = 0;
  double last_x = 1e300, last_y = 1e300;
  float last_z = 0;
  GLuint ms_fbo = 0, ms_colour = 0, ms_depth = 0, out_fbo = 0, out_colour = 0;
  GLuint shadow_fbo = 0, shadow_tex = 0;
  cv::Mat image;
  std::size_t mesh_triangles = 0;

  const Eigen::Vector3f sun_dir = Eigen::Vector3f(-0.45f, 0.35f, 0.80f).normalized();  // behind the start, high: lit faces towards the pile
  const Eigen::Vector3f fog_rgb{0.78f, 0.84f, 0.90f};

  void make_framebuffers() {
    const int samples = std::max(1, options.samples);
    glGenFramebuffers(1, &ms_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo);
    glGenRenderbuffers(1, &ms_colour);
    glBindRenderbuffer(GL_RENDERBUFFER, ms_colour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_RGBA8, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_colour);
    glGenRenderbuffers(1, &ms_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, ms_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_DEPTH_COMPONENT24, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("the multisampled scene framebuffer is incomplete (" + std::to_string(samples) + " samples)");
    glGenFramebuffers(1, &out_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, out_fbo);
    glGenRenderbuffers(1, &out_colour);
    glBindRenderbuffer(GL_RENDERBUFFER, out_colour);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, out_colour);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw GlError("the scene's resolve framebuffer is incomplete");
    if (options.shadow_size > 0) {
      glGenTextures(1, &shadow_tex);
      glBindTexture(GL_TEXTURE_2D, shadow_tex);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, options.shadow_size, options.shadow_size, 0, GL_DEPTH_COMPONENT,
                   GL_UNSIGNED_INT, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      glGenFramebuffers(1, &shadow_fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_tex, 0);
      glDrawBuffer(GL_NONE);
      glReadBuffer(GL_NONE);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("the shadow map's framebuffer is incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  void make_meshes(const SceneDesc& desc) {
    for (const SceneMesh& m : desc.meshes) {
      if (m.vertices.empty()) continue;
      MeshBuffer b;
      b.body = m.body;
      b.count = static_cast<GLsizei>(m.vertex_count());
      SceneMesh oriented = m;
      b.closed = orient_closed_parts(oriented);
      mesh_triangles += m.vertex_count() / 3;
      glGenVertexArrays(1, &b.vao);
      glBindVertexArray(b.vao);
      glGenBuffers(1, &b.vbo);
      glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(oriented.vertices.size() * sizeof(float)), oriented.vertices.data(),
                   GL_STATIC_DRAW);
      const GLsizei step = 9 * sizeof(float);
      for (int a = 0; a < 3; ++a) {
        glEnableVertexAttribArray(static_cast<GLuint>(a));
        glVertexAttribPointer(static_cast<GLuint>(a), 3, GL_FLOAT, GL_FALSE, step, reinterpret_cast<void*>(3 * a * sizeof(float)));
      }
      meshes.push_back(b);
    }
    glBindVertexArray(0);
  }

  void make_particles() {
    const std::vector<float> sphere = unit_sphere();
    sphere_count = static_cast<GLsizei>(sphere.size() / 3);
    glGenVertexArrays(1, &particle_vao);
    glBindVertexArray(particle_vao);
    glGenBuffers(1, &sphere_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sphere.size() * sizeof(float)), sphere.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glGenBuffers(1, &instance_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, instance_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(std::max(1, particle_cap) * 3 * sizeof(float)), nullptr, GL_STREAM_DRAW);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glVertexAttribDivisor(1, 1);
    glGenVertexArrays(1, &sky_vao);
    glGenVertexArrays(1, &path_vao);
    glBindVertexArray(path_vao);
    glGenBuffers(1, &path_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, path_vbo);
    path_capacity = 4096;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(path_capacity * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindVertexArray(0);
    path.reserve(path_capacity);
  }

  void set_lighting(GLuint p, const SceneCamera& cam, const Eigen::Matrix4f& vp, const Eigen::Matrix4f& light_vp) {
    glUseProgram(p);
    set_uniform(p, "view_proj", vp);
    set_uniform(p, "light_view_proj", light_vp);
    set_uniform(p, "sun_dir", sun_dir);
    set_uniform(p, "eye", cam.eye());
    set_uniform(p, "fog_rgb", fog_rgb);
    set_uniform(p, "fog_density", cam.kind() == CameraKind::kTop ? 0.0f : 0.0065f);
    set_uniform(p, "shadow_map", 0);
    set_uniform(p, "use_shadow", shadow_tex != 0 ? 1 : 0);
  }

  void draw_meshes(const SceneFrame& frame, GLuint program, bool cull = false) {
    const GLint loc = glGetUniformLocation(program, "model");
    for (const MeshBuffer& m : meshes) {
      if (m.body < 0 || static_cast<std::size_t>(m.body) >= frame.poses.size()) continue;
      if (cull) (m.closed ? glEnable : glDisable)(GL_CULL_FACE);
      const Eigen::Matrix4f model = model_of(frame.poses[static_cast<std::size_t>(m.body)]);
      glUniformMatrix4fv(loc, 1, GL_FALSE, model.data());
      glBindVertexArray(m.vao);
      glDrawArrays(GL_TRIANGLES, 0, m.count);
    }
  }

  // The closed meshes with their back faces culled (scene_mesh_winding.h); the colour pass's
  // projection flips y, which turns the front faces clockwise on screen.
  void draw_meshes_culled(const SceneFrame& frame, GLuint program) {
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
    draw_meshes(frame, program, true);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
  }

  Eigen::Matrix4f light_view_proj(const SceneFrame& frame) const {
    Eigen::Vector3f c(0, 0, 0);
    if (chassis_body >= 0 && static_cast<std::size_t>(chassis_body) < frame.poses.size()) {
      const BodyPose& p = frame.poses[static_cast<std::size_t>(chassis_body)];
      c = Eigen::Vector3f(float(p.p[0]), float(p.p[1]), float(p.p[2]));
    }
    const Eigen::Vector3f eye = c + 40.0f * sun_dir;
    const Eigen::Matrix4f v = look_at(eye.cast<double>(), c.cast<double>(), Eigen::Vector3d::UnitZ()).cast<float>();
    const float r = 9.0f, n = 20.0f, fr = 60.0f;
    Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
    p(0, 0) = 1.0f / r, p(1, 1) = 1.0f / r;
    p(2, 2) = -2.0f / (fr - n), p(2, 3) = -(fr + n) / (fr - n);
    p(3, 3) = 1.0f;
    return p * v;
  }
};

SceneRenderer::SceneRenderer(const SceneDesc& desc, cv::Size size, SceneOptions options)
    : impl_(std::make_unique<Impl>()), size_(size) {
  Impl& s = *impl_;
  s.options = options;
  s.size = size;
  s.marks = desc.marks;
  if (s.marks.size() > 8) s.marks.resize(8);
  s.chassis_body = desc.chassis_body;
  s.particle_radius = static_cast<float>(desc.particle_radius);
  s.particle_cap = desc.particle_cap;
  s.mesh_prog = make_program("mesh", shaders::kMeshVertex, shaders::kMeshFragment);
  s.depth_prog = make_program("depth", shaders::kDepthVertex, shaders::kDepthFragment);
  // The marks never change: the terrain program carries them as constants.
  std::string marks;
  for (const GroundMark& m : s.marks) {
    char call[192];
    std::snprintf(call, sizeof call, "albedo = %s(albedo, p, vec4(%.6f, %.6f, %.6f, %.6f), aa);\n    ",
                  m.kind == GroundMark::Kind::kZone ? "zone_mark" : "pile_mark", m.x0, m.y0, m.x1, m.y1);
    marks += call;
  }
  std::string terrain_fragment = shaders::kTerrainFragment;
  terrain_fragment.replace(terrain_fragment.find("/*MARKS*/"), 9, marks);
  s.terrain_prog = make_program("terrain", shaders::kTerrainVertex, terrain_fragment.c_str());
  s.particle_prog = make_program("particle", shaders::kParticleVertex, shaders::kParticleFragment);
  s.sky_prog = make_program("sky", shaders::kSkyVertex, shaders::kSkyFragment);
  s.flat_prog = make_program("flat", shaders::kFlatVertex, shaders::kFlatFragment);
  glUseProgram(s.terrain_prog);
  double lo_x = 1.0, lo_y = 1.0, hi_x = 0.0, hi_y = 0.0;  // empty: no marks
  for (std::size_t k = 0; k < s.marks.size(); ++k) {
    const GroundMark& m = s.marks[k];
    lo_x = k ? std::min(lo_x, m.x0) : m.x0, lo_y = k ? std::min(lo_y, m.y0) : m.y0;
    hi_x = k ? std::max(hi_x, m.x1) : m.x1, hi_y = k ? std::max(hi_y, m.y1) : m.y1;
  }
  glUniform4f(glGetUniformLocation(s.terrain_prog, "mark_bounds"), float(lo_x - 0.5), float(lo_y - 0.5),
              float(hi_x + 0.5), float(hi_y + 0.5));
  glUseProgram(0);
  s.make_framebuffers();
  s.make_meshes(desc);
  s.make_particles();
  if (!desc.ground.empty()) s.ground = std::make_unique<TerrainMesh>(desc.ground, 1);
  if (!desc.sand_base.empty())
    s.sand = std::make_unique<TerrainMesh>(desc.sand_base, desc.sand_stride, /*skip_bare=*/!desc.ground.empty());
  s.image.create(size, CV_8UC3);
}

SceneRenderer::~SceneRenderer() {
  Impl& s = *impl_;
  for (auto& m : s.meshes) {
    glDeleteBuffers(1, &m.vbo);
    glDeleteVertexArrays(1, &m.vao);
  }
  const GLuint buffers[] = {s.sphere_vbo, s.instance_vbo, s.path_vbo};
  glDeleteBuffers(3, buffers);
  const GLuint arrays[] = {s.particle_vao, s.sky_vao, s.path_vao};
  glDeleteVertexArrays(3, arrays);
  const GLuint rbs[] = {s.ms_colour, s.ms_depth, s.out_colour};
  glDeleteRenderbuffers(3, rbs);
  const GLuint fbos[] = {s.ms_fbo, s.out_fbo, s.shadow_fbo};
  glDeleteFramebuffers(3, fbos);
  if (s.shadow_tex) glDeleteTextures(1, &s.shadow_tex);
  for (GLuint p : {s.mesh_prog, s.depth_prog, s.terrain_prog, s.particle_prog, s.sky_prog, s.flat_prog}) glDeleteProgram(p);
}

std::size_t SceneRenderer::triangle_count() const {
  const Impl& s = *impl_;
  return s.mesh_triangles + (s.ground ? s.ground->triangle_count() : 0) + (s.sand ? s.sand->triangle_count() : 0);
}

void SceneRenderer::clear_path() {
  Impl& s = *impl_;
  s.path.clear();
  s.path_uploaded = 0;
  s.last_x = s.last_y = 1e300;
}

void SceneRenderer::trace_path(const SceneFrame& frame) {
  Impl& s = *impl_;
  if (s.chassis_body < 0 || static_cast<std::size_t>(s.chassis_body) >= frame.poses.size()) return;
  const BodyPose& p = frame.poses[static_cast<std::size_t>(s.chassis_body)];
  const double dx = p.p[0] - s.last_x, dy = p.p[1] - s.last_y;
  const double d = std::hypot(dx, dy);
  if (d < 0.25) return;
  // A ribbon 0.3 m wide across the direction of travel.
  double nx = 0, ny = 0;
  if (s.last_x < 1e299) nx = -dy / d, ny = dx / d;
  if (s.path.empty() && s.last_x >= 1e299) {
    s.last_x = p.p[0], s.last_y = p.p[1];
    return;
  }
  const float z = static_cast<float>(p.p[2]) + 0.05f;
  const float w = 0.15f;
  if (s.path.empty())  // the first segment's start
    s.path.insert(s.path.end(), {float(s.last_x + w * nx), float(s.last_y + w * ny), z, float(s.last_x - w * nx),
                                 float(s.last_y - w * ny), z});
  s.path.insert(s.path.end(), {float(p.p[0] + w * nx), float(p.p[1] + w * ny), z, float(p.p[0] - w * nx),
                               float(p.p[1] - w * ny), z});
  s.last_x = p.p[0], s.last_y = p.p[1];
}

const cv::Mat& SceneRenderer::render(const SceneFrame& frame, const SceneCamera& camera) {
  Impl& s = *impl_;
  const auto began = Clock::now();
  timings_.triangles = 0;
  timings_.sand_rows_uploaded = s.sand ? s.sand->update(frame.sand_height) : 0;

  // 1. Shadow map: the bodies' depth from the sun.
  const Eigen::Matrix4f light_vp = s.light_view_proj(frame);
  if (s.shadow_fbo) {
    glBindFramebuffer(GL_FRAMEBUFFER, s.shadow_fbo);
    glViewport(0, 0, s.options.shadow_size, s.options.shadow_size);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClear(GL_DEPTH_BUFFER_BIT);
    glUseProgram(s.depth_prog);
    set_uniform(s.depth_prog, "light_view_proj", light_vp);
    s.draw_meshes(frame, s.depth_prog);
  }
  if (s.options.time_passes) glFinish();
  timings_.shadow_ms = ms_since(began);

  // 2. Colour pass, multisampled. The projection flips y so that glReadPixels returns the top row first.
  const auto draw_began = Clock::now();
  glBindFramebuffer(GL_FRAMEBUFFER, s.ms_fbo);
  glViewport(0, 0, size_.width, size_.height);
  // The sky covers every pixel nothing else does: only the depth is cleared (from the top, without
  // a sky, the colour too).
  glClearColor(s.fog_rgb.x(), s.fog_rgb.y(), s.fog_rgb.z(), 1.0f);
  glClear(camera.kind() == CameraKind::kTop ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  if (s.options.samples > 1) glEnable(GL_MULTISAMPLE);
  Eigen::Matrix4f flip = Eigen::Matrix4f::Identity();
  flip(1, 1) = -1.0f;
  const Eigen::Matrix4f vp =
      flip * camera.projection(double(size_.width) / double(size_.height)) * camera.view();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, s.shadow_tex);

  // The bodies first (nearest in the cabin view: the depth test then rejects what they hide); from
  // the top they come last, over their path.
  const bool top = camera.kind() == CameraKind::kTop;
  s.set_lighting(s.mesh_prog, camera, vp, light_vp);
  if (!top) s.draw_meshes_culled(frame, s.mesh_prog);
  timings_.triangles += s.mesh_triangles;
  // Sand particles.
  const std::size_t np = std::min(frame.particles.size() / 3, static_cast<std::size_t>(std::max(0, s.particle_cap)));
  if (np > 0) {
    s.set_lighting(s.particle_prog, camera, vp, light_vp);
    set_uniform(s.particle_prog, "radius", s.particle_radius);
    glBindBuffer(GL_ARRAY_BUFFER, s.instance_vbo);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(np * 3 * sizeof(float)), frame.particles.data());
    glBindVertexArray(s.particle_vao);
    glDrawArraysInstanced(GL_TRIANGLES, 0, s.sphere_count, static_cast<GLsizei>(np));
    timings_.triangles += np * static_cast<std::size_t>(s.sphere_count / 3);
  }
  // Sand surface, then the ground pushed back by a polygon offset (where the sand is bare, the two
  // surfaces coincide: the sand's wins, with no z-fighting).
  s.set_lighting(s.terrain_prog, camera, vp, light_vp);
  set_uniform(s.terrain_prog, "line_scale", camera.kind() == CameraKind::kTop ? 0.6f : 1.0f);
  if (s.sand) {
    s.sand->draw();
    timings_.triangles += s.sand->triangle_count();
  }
  if (s.ground) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    s.ground->draw();
    glDisable(GL_POLYGON_OFFSET_FILL);
    timings_.triangles += s.ground->triangle_count();
  }
  // The path so far (the instructor's map): over everything on the ground.
  if (top && s.options.draw_path && s.path.size() >= 12) {
    glBindBuffer(GL_ARRAY_BUFFER, s.path_vbo);
    if (s.path.size() > s.path_capacity) {
      while (s.path_capacity < s.path.size()) s.path_capacity *= 2;
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(s.path_capacity * sizeof(float)), nullptr, GL_DYNAMIC_DRAW);
      s.path_uploaded = 0;
    }
    if (s.path_uploaded < s.path.size()) {
      glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(s.path_uploaded * sizeof(float)),
                      static_cast<GLsizeiptr>((s.path.size() - s.path_uploaded) * sizeof(float)), &s.path[s.path_uploaded]);
      s.path_uploaded = s.path.size();
    }
    glDisable(GL_DEPTH_TEST);
    glUseProgram(s.flat_prog);
    set_uniform(s.flat_prog, "view_proj", vp);
    set_uniform(s.flat_prog, "colour", Eigen::Vector3f(0.85f, 0.10f, 0.55f));
    glBindVertexArray(s.path_vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, static_cast<GLsizei>(s.path.size() / 3));
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);  // the machine over its path
  }
  if (top) {
    s.set_lighting(s.mesh_prog, camera, vp, light_vp);
    s.draw_meshes_culled(frame, s.mesh_prog);
  }
  // The sky last, behind everything (only the pixels nothing covered are shaded).
  if (camera.kind() != CameraKind::kTop) {
    glUseProgram(s.sky_prog);
    set_uniform(s.sky_prog, "inv_view_proj", Eigen::Matrix4f(vp.inverse()));
    set_uniform(s.sky_prog, "sun_dir", s.sun_dir);
    set_uniform(s.sky_prog, "fog_rgb", s.fog_rgb);
    glBindVertexArray(s.sky_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glBindVertexArray(0);
  if (s.options.time_passes) glFinish();
  timings_.draw_ms = ms_since(draw_began);

  // 3. Resolve the samples and read the image back (BGR, top row first).
  const auto resolve_began = Clock::now();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.ms_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.out_fbo);
  glBlitFramebuffer(0, 0, size_.width, size_.height, 0, 0, size_.width, size_.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  if (s.options.time_passes) glFinish();
  timings_.resolve_ms = ms_since(resolve_began);
  const auto readback_began = Clock::now();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.out_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, static_cast<GLint>(s.image.step / 3));
  glReadPixels(0, 0, size_.width, size_.height, GL_BGR, GL_UNSIGNED_BYTE, s.image.data);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  timings_.readback_ms = ms_since(readback_began);
  return s.image;
}

}  // namespace hudsim::scene
