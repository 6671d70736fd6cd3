#include "hud/image/image_file.h"

#include "hud/image/lazy_module.h"

namespace hudsim::image {
namespace {

using ReadFn = bool (*)(const char*, int, cv::Mat*);

const LazyModule& codecs() {
  static const LazyModule module(HUDSIM_IMAGE_MODULE_NAME, HUDSIM_IMAGE_MODULE);
  return module;
}

}  // namespace

cv::Mat read(const std::string& path, int flags) {
  static const auto read_image = reinterpret_cast<ReadFn>(codecs().symbol("hudsim_image_read"));
  cv::Mat out;
  read_image(path.c_str(), flags, &out);
  return out;
}

std::string codecs_module_path() { return codecs().path(); }

}  // namespace hudsim::image
