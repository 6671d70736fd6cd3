// A height field drawn as a lit grid mesh (the rigid ground, the sand field's surface). The sand's
// surface changes where the bucket digs and dumps: update() compares the new heights row by row with
// the drawn ones and re-uploads only the changed rows (and their neighbours, whose normals change),
// with glBufferSubData. Level of detail: every `stride`-th node of the source grid is a vertex.
// Vertex: position (3), normal (3), sand depth above the base (1).
// With `skip_bare`, quads whose four corners lie on the base are not drawn (the ground mesh under
// the field draws that surface): each quad row has a fixed slice of the index buffer, rewritten
// with the row, and each row with sand is one glDrawElements (Mesa 22's llvmpipe drew nothing for a
// glMultiDrawElements with empty rows in it).
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <span>
#include <vector>

#include "hud/scene/scene_types.h"

namespace hudsim::scene {

class TerrainMesh {
 public:
  // Needs a current GL context. `base` is the rigid ground under the surface (its depth is 0).
  TerrainMesh(const HeightGrid& base, int stride, bool skip_bare = false);
  ~TerrainMesh();
  TerrainMesh(const TerrainMesh&) = delete;
  TerrainMesh& operator=(const TerrainMesh&) = delete;

  // The surface at the source grid's nodes (base.nx x base.ny); empty: the base. Returns the rows
  // uploaded (0 when nothing changed).
  int update(std::span<const float> surface);
  void draw() const;
  std::size_t triangle_count() const;  // drawn
  int rows() const { return my_; }

 private:
  void build_rows(int j0, int j1);  // normals and vertices of rows j0..j1 (inclusive)
  void build_quads(int q);          // the index slice of quad row q (between rows q and q + 1)
  int mx_ = 0, my_ = 0, stride_ = 1;
  int snx_ = 0;                     // source grid width
  double x0_ = 0, y0_ = 0, dx_ = 1;  // of the drawn grid
  std::vector<float> base_, height_, vertices_;  // per drawn node
  std::vector<unsigned char> dirty_;
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei index_count_ = 0;
  bool skip_bare_ = false;
  std::vector<std::uint32_t> index_;         // (my - 1) slices of (mx - 1) 6
  std::vector<GLsizei> row_count_;           // (my - 1) indices used in each slice
  std::vector<const void*> row_offset_;      // (my - 1) byte offsets of the slices
};

}  // namespace hudsim::scene
