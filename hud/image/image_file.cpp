#include "hud/image/image_file.h"

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <system_error>

namespace hudsim::image {
namespace {

using ReadFn = bool (*)(const char*, int, cv::Mat*);

// Beside the program first (bin/../lib, so a moved build tree still finds it), then where the
// build put it.
std::string resolve_module() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = exe.parent_path().parent_path() / "lib" / HUDSIM_IMAGE_MODULE_NAME;
    if (std::filesystem::is_regular_file(beside, ec)) return beside.string();
  }
  return HUDSIM_IMAGE_MODULE;
}

struct Codecs {
  std::string path;
  ReadFn read = nullptr;
  std::string error;  // why the module could not be loaded
};

const Codecs& codecs() {
  static Codecs c;
  static std::once_flag once;
  std::call_once(once, [] {
    c.path = resolve_module();
    void* handle = dlopen(c.path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      c.error = why ? why : "dlopen failed";
      return;
    }
    c.read = reinterpret_cast<ReadFn>(dlsym(handle, "hudsim_image_read"));
    if (!c.read) c.error = "the module has no hudsim_image_read";
  });
  return c;
}

}  // namespace

cv::Mat read(const std::string& path, int flags) {
  const Codecs& c = codecs();
  if (!c.read) throw std::runtime_error("cannot load the image decoders (" + c.path + "): " + c.error);
  cv::Mat out;
  c.read(path.c_str(), flags, &out);
  return out;
}

std::string codecs_module_path() { return codecs().path; }

}  // namespace hudsim::image
