// The image decoders as a loadable module (see image_file.h): the one place that calls
// cv::imread for content images. A C entry point, so image_file.cpp finds it by a plain name.
#include <opencv2/imgcodecs.hpp>

extern "C" __attribute__((visibility("default"))) bool hudsim_image_read(const char* path, int flags, cv::Mat* out) {
  try {
    *out = cv::imread(path, flags);
  } catch (const cv::Exception&) {
    out->release();  // a decoder that gives up on a damaged file: the same as "not an image"
  }
  return !out->empty();
}
