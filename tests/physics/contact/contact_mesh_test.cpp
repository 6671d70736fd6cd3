// Meshes through assimp: every format written by the test into a temporary directory loads to
// the same box (and the fitted box recovers it); scale and up axis; missing and corrupt files
// give an error naming the file and the reason.
#include "physics/contact/contact_mesh.h"

#include "physics/contact/contact_obb.h"
#include "physics/contact/contact_test_util.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hudsim::physics::contact {
namespace {

namespace fs = std::filesystem;
using testing::box_mesh;
using testing::same_axes;

class ContactMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hudsim_contact_mesh_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    truth_ = Obb{Vec3(0.25, -0.5, 1.0), Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(0.8, 0.5, 0.25)};
    mesh_ = box_mesh(truth_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  void expect_box(const Mesh& m, double tol) {
    EXPECT_EQ(m.triangles.size(), 12u);
    const Obb fit = fit_obb(m.vertices, m.triangles, ObbFit::kMinVolume);
    EXPECT_NEAR(fit.volume(), truth_.volume(), tol * truth_.volume());
    EXPECT_NEAR((fit.p - truth_.p).norm(), 0.0, tol);
    EXPECT_TRUE(same_axes(fit.R, truth_.R, tol));
  }
  std::string obj() const {
    std::ostringstream s;
    s.precision(17);
    for (const Vec3& v : mesh_.v) s << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh_.t) s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    return s.str();
  }
  std::string stl_ascii() const {
    std::ostringstream s;
    s.precision(17);
    s << "solid box\n";
    for (const auto& t : mesh_.t) {
      const Vec3 n = (mesh_.v[t[1]] - mesh_.v[t[0]]).cross(mesh_.v[t[2]] - mesh_.v[t[0]]).normalized();
      s << " facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n  outer loop\n";
      for (int i : t) s << "   vertex " << mesh_.v[i].x() << ' ' << mesh_.v[i].y() << ' ' << mesh_.v[i].z() << '\n';
      s << "  endloop\n endfacet\n";
    }
    s << "endsolid box\n";
    return s.str();
  }
  static void put_f32(std::string& b, double x) {
    const float f = static_cast<float>(x);
    char c[4];
    std::memcpy(c, &f, 4);
    b.append(c, 4);
  }
  static void put_u32(std::string& b, std::uint32_t x) {
    char c[4];
    std::memcpy(c, &x, 4);
    b.append(c, 4);
  }
  std::string stl_binary() const {
    std::string b(80, ' ');
    b.replace(0, 9, "hudsimbox");
    put_u32(b, static_cast<std::uint32_t>(mesh_.t.size()));
    for (const auto& t : mesh_.t) {
      const Vec3 n = (mesh_.v[t[1]] - mesh_.v[t[0]]).cross(mesh_.v[t[2]] - mesh_.v[t[0]]).normalized();
      for (int k = 0; k < 3; ++k) put_f32(b, n[k]);
      for (int i : t)
        for (int k = 0; k < 3; ++k) put_f32(b, mesh_.v[i][k]);
      b.append(2, '\0');
    }
    return b;
  }
  std::string ply() const {
    std::ostringstream s;
    s.precision(17);
    s << "ply\nformat ascii 1.0\nelement vertex " << mesh_.v.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh_.t.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vec3& v : mesh_.v) s << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh_.t) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    return s.str();
  }
  std::string off() const {
    std::ostringstream s;
    s.precision(17);
    s << "OFF\n" << mesh_.v.size() << ' ' << mesh_.t.size() << " 0\n";
    for (const Vec3& v : mesh_.v) s << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh_.t) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    return s.str();
  }
  // glTF 2.0 buffer: float positions then uint16 indices.
  std::string gltf_buffer() const {
    std::string b;
    for (const Vec3& v : mesh_.v)
      for (int k = 0; k < 3; ++k) put_f32(b, v[k]);
    for (const auto& t : mesh_.t)
      for (int i : t) {
        const std::uint16_t u = static_cast<std::uint16_t>(i);
        char c[2];
        std::memcpy(c, &u, 2);
        b.append(c, 2);
      }
    return b;
  }
  std::string gltf_json(const std::string& buffer_uri) const {
    Vec3 lo = mesh_.v[0], hi = mesh_.v[0];
    for (const Vec3& v : mesh_.v) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    const std::size_t npos = mesh_.v.size() * 12, nidx = mesh_.t.size() * 6;
    std::ostringstream s;
    s.precision(9);
    s << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
      << R"("buffers":[{"byteLength":)" << npos + nidx << buffer_uri << "}],"
      << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" << npos << R"(,"target":34962},)"
      << R"({"buffer":0,"byteOffset":)" << npos << R"(,"byteLength":)" << nidx << R"(,"target":34963}],)"
      << R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" << mesh_.v.size() << R"(,"type":"VEC3","min":[)"
      << lo.x() << ',' << lo.y() << ',' << lo.z() << "],\"max\":[" << hi.x() << ',' << hi.y() << ',' << hi.z() << "]},"
      << R"({"bufferView":1,"componentType":5123,"count":)" << mesh_.t.size() * 3 << R"(,"type":"SCALAR"}]})";
    return s.str();
  }
  static std::string base64(const std::string& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
      const unsigned n = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) | static_cast<unsigned char>(in[i + 2]);
      out += {k[(n >> 18) & 63], k[(n >> 12) & 63], k[(n >> 6) & 63], k[n & 63]};
    }
    if (i + 1 == in.size()) {
      const unsigned n = static_cast<unsigned char>(in[i]) << 16;
      out += {k[(n >> 18) & 63], k[(n >> 12) & 63], '=', '='};
    } else if (i + 2 == in.size()) {
      const unsigned n = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
      out += {k[(n >> 18) & 63], k[(n >> 12) & 63], k[(n >> 6) & 63], '='};
    }
    return out;
  }
  std::string gltf() const {
    return gltf_json(R"(,"uri":"data:application/octet-stream;base64,)" + base64(gltf_buffer()) + "\"");
  }
  std::string glb() const {
    std::string json = gltf_json("");
    while (json.size() % 4) json += ' ';
    std::string bin = gltf_buffer();
    while (bin.size() % 4) bin += '\0';
    std::string b;
    put_u32(b, 0x46546C67u);  // "glTF"
    put_u32(b, 2);
    put_u32(b, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    put_u32(b, static_cast<std::uint32_t>(json.size()));
    put_u32(b, 0x4E4F534Au);  // "JSON"
    b += json;
    put_u32(b, static_cast<std::uint32_t>(bin.size()));
    put_u32(b, 0x004E4942u);  // "BIN\0"
    b += bin;
    return b;
  }

  fs::path dir_;
  Obb truth_;
  testing::TriMesh mesh_;
};

TEST_F(ContactMesh, EveryWrittenFormatLoadsTheBox) {
  // assimp stores coordinates as 32-bit floats (ai_real): tolerance of float rounding.
  expect_box(load_mesh(write("box.obj", obj())), 1e-6);
  expect_box(load_mesh(write("box.ply", ply())), 1e-6);
  expect_box(load_mesh(write("box.off", off())), 1e-6);
  expect_box(load_mesh(write("box.stl", stl_ascii())), 1e-6);
  expect_box(load_mesh(write("box_binary.stl", stl_binary())), 1e-6);
  expect_box(load_mesh(write("box.gltf", gltf())), 1e-6);
  expect_box(load_mesh(write("box.glb", glb())), 1e-6);
}

TEST_F(ContactMesh, ReportsTheSupportedExtensions) {
  const auto ext = supported_mesh_extensions();
  for (const char* e : {".obj", ".gltf", ".glb", ".stl", ".ply", ".off", ".fbx", ".dae", ".3ds"})
    EXPECT_NE(std::find(ext.begin(), ext.end(), e), ext.end()) << e;
}

TEST_F(ContactMesh, ScaleAndUpAxisAreApplied) {
  const fs::path p = write("box.obj", obj());
  const Mesh plain = load_mesh(p);
  const Mesh y_up = load_mesh(p, MeshImport{{2.0, 3.0, 0.5}, dsl::MeshUpAxis::kY});
  const Mesh x_up = load_mesh(p, MeshImport{{1.0, 1.0, 1.0}, dsl::MeshUpAxis::kX});
  ASSERT_EQ(plain.vertices.size(), y_up.vertices.size());
  for (std::size_t i = 0; i < plain.vertices.size(); ++i) {
    const Vec3& v = plain.vertices[i];
    // Y-up file: file y becomes world z, file z becomes world -y; scale is per file axis.
    EXPECT_NEAR((y_up.vertices[i] - Vec3(2.0 * v.x(), -0.5 * v.z(), 3.0 * v.y())).norm(), 0.0, 1e-12);
    EXPECT_NEAR((x_up.vertices[i] - Vec3(-v.z(), v.y(), v.x())).norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(up_axis_to_z(dsl::MeshUpAxis::kY).determinant(), 1.0, 1e-15);
  EXPECT_NEAR(up_axis_to_z(dsl::MeshUpAxis::kX).determinant(), 1.0, 1e-15);
}

// The message is "<file>: <reason>" and the reason contains the expected words.
void expect_error(const fs::path& p, const std::string& words, const MeshImport& import = {}) {
  try {
    load_mesh(p, import);
    ADD_FAILURE() << p << " loaded but should fail";
  } catch (const MeshError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": ", 0), 0u) << e.what();
    EXPECT_NE(e.reason().find(words), std::string::npos) << e.what();
  }
}

TEST_F(ContactMesh, MissingAndCorruptFilesNameTheFileAndTheReason) {
  expect_error(dir_ / "absent.obj", "no such file");
  expect_error(dir_, "is a directory");
  expect_error(write("empty.stl", ""), "file is empty");
  expect_error(write("box.notamesh", obj()), "unknown mesh format '.notamesh'");
  expect_error(write("bad.gltf", R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{)"), "corrupt");
  expect_error(write("bad.glb", std::string("glTF\x02\0\0\0\xff\xff\0\0", 12)), "corrupt");
  expect_error(write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nend_header\n1 2\n"), "corrupt");
  std::string truncated = stl_binary();
  truncated.resize(84 + 20);  // header says 12 triangles, the file holds less than one
  expect_error(write("truncated.stl", truncated), "corrupt");
  expect_error(write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"), "no triangles");
  expect_error(write("box.obj", obj()), "scale", MeshImport{{1.0, 0.0, 1.0}, dsl::MeshUpAxis::kZ});
}

}  // namespace
}  // namespace hudsim::physics::contact
