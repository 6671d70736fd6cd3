// The OpenGL 3.3 core context the scene is drawn with. Headless: EGL on Mesa's surfaceless platform
// (EGL_MESA_platform_surfaceless, llvmpipe on a machine without a GPU), no X server, no window; the
// renderer draws into its own framebuffer objects and reads them back. GL functions are loaded
// through libepoxy.
//
// create_headless() never aborts: when libEGL / libGL / Mesa's drivers are missing or no 3.3 core
// context can be made, it returns null and `why` says what failed and which Debian packages to
// install (the commands print it and exit 2).
#pragma once

#include <memory>
#include <string>

namespace hudsim::scene {

class GlContext {
 public:
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  static std::unique_ptr<GlContext> create_headless(std::string& why);
  void make_current() const;
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& version() const { return version_; }    // GL_VERSION

 private:
  GlContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string renderer_, version_;
};

// What to install when no context can be made (appended to `why`).
inline constexpr const char* kGlPackagesHint =
    "install the Debian packages libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri (tools/setup.sh does)";

}  // namespace hudsim::scene
