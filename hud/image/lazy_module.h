// A shared library of the project opened on first use (dlopen): OpenCV's image decoders
// (image_file.h), ODE's collision spaces (physics/contact/contact_broadphase.h) and assimp's mesh
// importers (physics/contact/contact_mesh.h).
//
// Why: every library a program links is loaded and relocated at its start, used or not. OpenCV's
// decoders pull in GDAL (~140 libraries, ~160 ms); ODE and assimp ~11 ms of hudlint's ~28 ms
// start-up, though a machine without contact boxes or meshes never calls them. A module is
// found beside the program (bin/../lib/<file>, so a moved build tree still finds it), else where
// the build put it.
#pragma once

#include <string>

namespace hudsim::image {

class LazyModule {
 public:
  // `file`: the module's file name; `built`: its path in the build tree.
  LazyModule(std::string file, std::string built);
  LazyModule(const LazyModule&) = delete;
  LazyModule& operator=(const LazyModule&) = delete;

  // The address of `name` in the module, opened on the first call (thread-safe). Throws
  // std::runtime_error naming the module when it cannot be opened or has no such symbol (a
  // broken installation, not a content error).
  void* symbol(const char* name) const;
  // The module's path as this program resolves it (for messages and tests).
  std::string path() const;

 private:
  void open() const;
  std::string file_, built_;
  mutable std::string path_, error_;
  mutable void* handle_ = nullptr;
  mutable bool opened_ = false;
};

}  // namespace hudsim::image
