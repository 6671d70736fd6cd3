// Content images through the lazily loaded decoders (hud/image/image_file.h): the same pixels as
// OpenCV's own imread, an empty result for what is not an image, and the module found beside the
// program.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hud/image/image_file.h"

namespace {

const std::string kImage = std::string(HUDSIM_CONTENT_DIR) + "/images/fuel.png";

TEST(ImageFile, ReadsThePixelsOpenCvReads) {
  for (int flags : {int{cv::IMREAD_UNCHANGED}, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH, int{cv::IMREAD_COLOR}}) {
    const cv::Mat ours = hudsim::image::read(kImage, flags);
    const cv::Mat theirs = cv::imread(kImage, flags);
    ASSERT_FALSE(ours.empty());
    ASSERT_EQ(ours.size(), theirs.size());
    ASSERT_EQ(ours.type(), theirs.type());
    EXPECT_EQ(cv::norm(ours, theirs, cv::NORM_INF), 0.0) << "flags " << flags;
  }
}

TEST(ImageFile, WhatIsNotAnImageIsEmpty) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "hudsim_image_file_test";
  std::filesystem::create_directories(dir);
  const std::string text = (dir / "not_an_image.png").string();
  std::ofstream(text) << "hudsim 1 hud\n";
  const std::string truncated = (dir / "truncated.png").string();
  {
    std::ifstream in(kImage, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  }
  EXPECT_TRUE(hudsim::image::read(text, cv::IMREAD_UNCHANGED).empty());
  EXPECT_TRUE(hudsim::image::read((dir / "missing.png").string(), cv::IMREAD_UNCHANGED).empty());
  EXPECT_TRUE(hudsim::image::read(dir.string(), cv::IMREAD_UNCHANGED).empty());  // a folder
  // A damaged PNG: libpng may give up (empty) or decode the rows it has; it must not throw or crash.
  EXPECT_NO_THROW(hudsim::image::read(truncated, cv::IMREAD_UNCHANGED));
  std::filesystem::remove_all(dir);
}

TEST(ImageFile, TheDecodersAreTheBuildsModule) {
  const std::filesystem::path module = hudsim::image::codecs_module_path();
  EXPECT_TRUE(std::filesystem::is_regular_file(module)) << module;
  EXPECT_EQ(module.filename(), "hudsim_imgcodecs.so");
  EXPECT_EQ(std::filesystem::canonical(module).parent_path(),
            std::filesystem::canonical(std::filesystem::path(HUDSIM_BUILD_DIR) / "lib"));
}

}  // namespace
