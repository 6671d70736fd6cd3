#include "hud/image/lazy_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <system_error>

namespace hudsim::image {

namespace {
std::mutex g_open;  // dlopen is thread-safe; the once-only bookkeeping here is guarded
}  // namespace

LazyModule::LazyModule(std::string file, std::string built) : file_(std::move(file)), built_(std::move(built)) {}

void LazyModule::open() const {
  std::lock_guard<std::mutex> lock(g_open);
  if (opened_) return;
  opened_ = true;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path beside = ec ? std::filesystem::path() : exe.parent_path().parent_path() / "lib" / file_;
  path_ = !beside.empty() && std::filesystem::is_regular_file(beside, ec) ? beside.string() : built_;
  handle_ = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    error_ = why ? why : "dlopen failed";
  }
}

void* LazyModule::symbol(const char* name) const {
  open();
  if (!handle_) throw std::runtime_error("cannot load the module " + path_ + ": " + error_);
  void* s = dlsym(handle_, name);
  if (!s) throw std::runtime_error("the module " + path_ + " has no " + name);
  return s;
}

std::string LazyModule::path() const {
  open();
  return path_;
}

}  // namespace hudsim::image
