// Back-face culling for the body meshes: a closed mesh wound consistently hides its back faces
// behind its front faces, so they can be culled (at 4x MSAA llvmpipe otherwise pays the depth test
// of every sample of every hidden face). orient_closed_parts() finds the mesh's parts (triangles
// joined by shared edges, vertices matched by exact position); if every part is closed (each edge
// used by exactly two of its triangles, once in each direction), it rewinds the parts wound
// inside out (negative signed volume: e.g. the generated wheels) so that every face is
// counter-clockwise seen from outside, and returns true. Otherwise (an open or inconsistently wound
// mesh, edges shared by more than two faces) it changes nothing and returns false: draw that mesh
// two-sided. The normals are left as they are (the mesh shader turns them towards the viewer).
#pragma once

#include "hud/scene/scene_types.h"

namespace hudsim::scene {

bool orient_closed_parts(SceneMesh& mesh);

}  // namespace hudsim::scene
