#include "hud/scene/scene_gl_context.h"

#include <dlfcn.h>
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace hudsim::scene {

namespace {

// libepoxy dlopens libEGL.so.1 and libGL.so.1 on first use and aborts if they are missing: look first.
bool library_present(const char* name, std::string& why) {
  void* h = dlopen(name, RTLD_LAZY | RTLD_LOCAL);
  if (!h) {
    why = std::string("cannot load ") + name + " (" + dlerror() + "); " + kGlPackagesHint;
    return false;
  }
  dlclose(h);
  return true;
}

bool has_extension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view all(list);
  for (std::size_t pos = 0; (pos = all.find(name, pos)) != std::string_view::npos; pos += name.size()) {
    const bool start = pos == 0 || all[pos - 1] == ' ';
    const bool end = pos + name.size() == all.size() || all[pos + name.size()] == ' ';
    if (start && end) return true;
  }
  return false;
}

std::string egl_error_text() {
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04x", eglGetError());
  return buf;
}

}  // namespace

std::unique_ptr<GlContext> GlContext::create_headless(std::string& why) {
  if (!library_present("libEGL.so.1", why) || !library_present("libGL.so.1", why)) return nullptr;
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless") || !has_extension(client, "EGL_EXT_platform_base")) {
    why = std::string("EGL has no surfaceless platform (EGL_MESA_platform_surfaceless): Mesa's EGL is missing; ") +
          kGlPackagesHint;
    return nullptr;
  }
  // eglGetPlatformDisplayEXT: libepoxy's EGL 1.5 eglGetPlatformDisplay aborts on Mesa 22's lookup,
  // and plain eglGetDisplay needs an X display.
  EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
    why = "cannot initialise EGL's surfaceless display (" + egl_error_text() + "): Mesa's drivers are missing; " +
          kGlPackagesHint;
    return nullptr;
  }
  if (!has_extension(eglQueryString(dpy, EGL_EXTENSIONS), "EGL_KHR_no_config_context") ||
      !eglBindAPI(EGL_OPENGL_API)) {
    why = "EGL cannot make an OpenGL context without a config (" + egl_error_text() + "); " + kGlPackagesHint;
    eglTerminate(dpy);
    return nullptr;
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (ctx == EGL_NO_CONTEXT) {
    why = "cannot create an OpenGL 3.3 core context (" + egl_error_text() + "); " + kGlPackagesHint;
    eglTerminate(dpy);
    return nullptr;
  }
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    why = "cannot make the OpenGL context current (" + egl_error_text() + ")";
    eglDestroyContext(dpy, ctx);
    eglTerminate(dpy);
    return nullptr;
  }
  std::unique_ptr<GlContext> c(new GlContext());
  c->display_ = dpy;
  c->context_ = ctx;
  const auto text = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  c->renderer_ = text(GL_RENDERER);
  c->version_ = text(GL_VERSION);
  if (epoxy_gl_version() < 33) {
    why = "the OpenGL context is version " + c->version_ + ", the scene needs 3.3 core; " + kGlPackagesHint;
    return nullptr;
  }
  return c;
}

void GlContext::make_current() const {
  eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_));
}

GlContext::~GlContext() {
  if (!display_) return;
  EGLDisplay dpy = static_cast<EGLDisplay>(display_);
  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_) eglDestroyContext(dpy, static_cast<EGLContext>(context_));
  // No eglTerminate: the surfaceless display is one per process and other contexts may live on it.
}

}  // namespace hudsim::scene
