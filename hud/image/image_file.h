// Reading the content's image files (HUD images, height maps) with OpenCV's decoders, which are
// loaded only when the first image is read.
//
// Why not link opencv_imgcodecs: on Debian it pulls in GDAL and with it ~140 shared libraries,
// whose loading and relocation cost every program ~160 ms at start-up whether it reads an image
// or not (hudlint on a file without images spent most of its time in the dynamic loader). The
// decoders live in a small module (hudsim_imgcodecs, image_codecs_module.cpp) opened with dlopen
// on the first read; programs that write images (frames, plots) link imgcodecs themselves.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace hudsim::image {

// cv::imread(path, flags) through the lazily loaded decoders: an empty Mat when the file cannot be
// decoded (missing, unreadable, not an image). Throws std::runtime_error naming the module when
// the decoders themselves cannot be loaded (a broken installation, not a content error).
cv::Mat read(const std::string& path, int flags);

// The module's path as this program resolves it (for messages and tests).
std::string codecs_module_path();

}  // namespace hudsim::image
