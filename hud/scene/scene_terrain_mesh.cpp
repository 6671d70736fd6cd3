#include "hud/scene/scene_terrain_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace hudsim::scene {

namespace {
constexpr int kFloats = 7;
}

TerrainMesh::TerrainMesh(const HeightGrid& base, int stride, bool skip_bare) {
  stride_ = std::max(1, stride);
  skip_bare_ = skip_bare;
  snx_ = base.nx;
  mx_ = (base.nx - 1) / stride_ + 1;
  my_ = (base.ny - 1) / stride_ + 1;
  x0_ = base.x0, y0_ = base.y0, dx_ = base.dx * stride_;
  base_.resize(static_cast<std::size_t>(mx_) * my_);
  for (int j = 0; j < my_; ++j)
    for (int i = 0; i < mx_; ++i)
      base_[static_cast<std::size_t>(j) * mx_ + i] = base.height[static_cast<std::size_t>(j * stride_) * base.nx + i * stride_];
  height_ = base_;
  vertices_.assign(base_.size() * kFloats, 0.0f);
  dirty_.assign(static_cast<std::size_t>(my_), 0);
  build_rows(0, my_ - 1);

  const std::size_t slice = static_cast<std::size_t>(mx_ - 1) * 6;
  index_.assign(slice * (my_ - 1), 0u);
  row_count_.assign(static_cast<std::size_t>(my_ - 1), 0);
  row_offset_.resize(static_cast<std::size_t>(my_ - 1));
  for (int q = 0; q + 1 < my_; ++q) {
    row_offset_[static_cast<std::size_t>(q)] = reinterpret_cast<const void*>(q * slice * sizeof(std::uint32_t));
    build_quads(q);
  }
  index_count_ = static_cast<GLsizei>(index_.size());
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(float)), vertices_.data(), GL_DYNAMIC_DRAW);
  glGenBuffers(1, &ibo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index_.size() * sizeof(std::uint32_t)), index_.data(),
               skip_bare_ ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW);
  const GLsizei step = kFloats * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, step, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, step, reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, step, reinterpret_cast<void*>(6 * sizeof(float)));
  glBindVertexArray(0);
}

TerrainMesh::~TerrainMesh() {
  glDeleteBuffers(1, &ibo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void TerrainMesh::build_quads(int q) {
  const std::size_t slice = static_cast<std::size_t>(mx_ - 1) * 6;
  std::uint32_t* out = &index_[static_cast<std::size_t>(q) * slice];
  GLsizei n = 0;
  const float* d0 = &vertices_[static_cast<std::size_t>(q) * mx_ * kFloats + 6];
  const float* d1 = d0 + static_cast<std::size_t>(mx_) * kFloats;
  for (int i = 0; i + 1 < mx_; ++i) {
    if (skip_bare_ && d0[i * kFloats] == 0.0f && d0[(i + 1) * kFloats] == 0.0f && d1[i * kFloats] == 0.0f &&
        d1[(i + 1) * kFloats] == 0.0f)
      continue;
    const std::uint32_t a = q * mx_ + i, b = a + 1, c = a + mx_, d = c + 1;
    out[n++] = a, out[n++] = b, out[n++] = d, out[n++] = a, out[n++] = d, out[n++] = c;
  }
  row_count_[static_cast<std::size_t>(q)] = n;
}

std::size_t TerrainMesh::triangle_count() const {
  std::size_t n = 0;
  for (GLsizei c : row_count_) n += static_cast<std::size_t>(c);
  return n / 3;
}

void TerrainMesh::build_rows(int j0, int j1) {
  j0 = std::max(0, j0), j1 = std::min(my_ - 1, j1);
  auto h = [&](int i, int j) {
    i = std::clamp(i, 0, mx_ - 1), j = std::clamp(j, 0, my_ - 1);
    return height_[static_cast<std::size_t>(j) * mx_ + i];
  };
  const float inv = static_cast<float>(0.5 / dx_);
  for (int j = j0; j <= j1; ++j)
    for (int i = 0; i < mx_; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * mx_ + i;
      float* v = &vertices_[k * kFloats];
      const float gx = (h(i + 1, j) - h(i - 1, j)) * inv, gy = (h(i, j + 1) - h(i, j - 1)) * inv;
      const float n = 1.0f / std::sqrt(gx * gx + gy * gy + 1.0f);
      v[0] = static_cast<float>(x0_ + i * dx_);
      v[1] = static_cast<float>(y0_ + j * dx_);
      v[2] = height_[k];
      v[3] = -gx * n, v[4] = -gy * n, v[5] = n;
      v[6] = height_[k] - base_[k];
    }
}

int TerrainMesh::update(std::span<const float> surface) {
  if (surface.empty()) return 0;
  std::fill(dirty_.begin(), dirty_.end(), 0);
  bool any = false;
  for (int j = 0; j < my_; ++j) {
    const float* src = surface.data() + static_cast<std::size_t>(j * stride_) * snx_;
    float* dst = &height_[static_cast<std::size_t>(j) * mx_];
    for (int i = 0; i < mx_; ++i) {
      const float s = src[i * stride_];
      if (s != dst[i]) dst[i] = s, dirty_[static_cast<std::size_t>(j)] = 1;
    }
    any = any || dirty_[static_cast<std::size_t>(j)];
  }
  if (!any) return 0;
  // A changed row changes the normals of the rows beside it: upload runs of [changed - 1, changed + 1].
  int uploaded = 0;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  for (int j = 0; j < my_;) {
    if (!dirty_[static_cast<std::size_t>(j)]) {
      ++j;
      continue;
    }
    int end = j;
    while (end + 1 < my_ && (dirty_[static_cast<std::size_t>(end + 1)] || (end + 2 < my_ && dirty_[static_cast<std::size_t>(end + 2)])))
      ++end;
    const int r0 = std::max(0, j - 1), r1 = std::min(my_ - 1, end + 1);
    build_rows(r0, r1);
    const std::size_t first = static_cast<std::size_t>(r0) * mx_ * kFloats;
    const std::size_t count = static_cast<std::size_t>(r1 - r0 + 1) * mx_ * kFloats;
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * sizeof(float)), static_cast<GLsizeiptr>(count * sizeof(float)),
                    &vertices_[first]);
    if (skip_bare_) {  // the quad rows touching the changed rows: q = r0 - 1 .. r1
      const int q0 = std::max(0, r0 - 1), q1 = std::min(my_ - 2, r1);
      for (int q = q0; q <= q1; ++q) build_quads(q);
      const std::size_t slice = static_cast<std::size_t>(mx_ - 1) * 6;
      glBindVertexArray(vao_);  // the element buffer is the vertex array's
      glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLintptr>(q0 * slice * sizeof(std::uint32_t)),
                      static_cast<GLsizeiptr>((q1 - q0 + 1) * slice * sizeof(std::uint32_t)), &index_[q0 * slice]);
      glBindVertexArray(0);
    }
    uploaded += r1 - r0 + 1;
    j = end + 2;
  }
  return uploaded;
}

void TerrainMesh::draw() const {
  glBindVertexArray(vao_);
  if (!skip_bare_) {
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    return;
  }
  for (std::size_t q = 0; q < row_count_.size(); ++q)
    if (row_count_[q] > 0) glDrawElements(GL_TRIANGLES, row_count_[q], GL_UNSIGNED_INT, row_offset_[q]);
}

}  // namespace hudsim::scene
