// Golden-image comparison for the HUD snapshot tests.
//
//   Goldens:  tests/snapshots/<folder>/<name>.png (committed; folder "hud" or "scene").
//   Compare:  a pixel differs when any channel differs by more than kChannelTolerance (of 255);
//             the test fails when more than kMaxDifferingPixels pixels differ.
//   Failure:  <build>/snapshots/<folder>/<name>.{expected,actual,diff}.png are written and the first
//             differing pixel is printed.
//   Refresh:  only with HUDSIM_UPDATE_SNAPSHOTS=1 in the environment. A missing golden FAILS.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace hudsim::hud::testing {

inline constexpr int kChannelTolerance = 12;    // of 255, per channel (anti-aliasing differences)
inline constexpr int kMaxDifferingPixels = 40;  // per image

inline std::filesystem::path golden_dir(const std::string& folder = "hud") {
  return std::filesystem::path(HUDSIM_TESTS_DIR) / "snapshots" / folder;
}
inline std::filesystem::path failure_dir(const std::string& folder = "hud") {
  return std::filesystem::path(HUDSIM_BUILD_DIR) / "snapshots" / folder;
}
inline bool updating_snapshots() {
  const char* v = std::getenv("HUDSIM_UPDATE_SNAPSHOTS");
  return v && std::string(v) == "1";
}

// Compares a BGR image with its golden; returns an assertion result with a full explanation.
inline ::testing::AssertionResult matches_snapshot(const std::string& name, const cv::Mat& actual,
                                                   const std::string& folder = "hud") {
  namespace fs = std::filesystem;
  const fs::path golden = golden_dir(folder) / (name + ".png");
  if (updating_snapshots()) {
    fs::create_directories(golden.parent_path());
    if (!cv::imwrite(golden.string(), actual))
      return ::testing::AssertionFailure() << "cannot write golden " << golden;
    return ::testing::AssertionSuccess() << "golden refreshed: " << golden;
  }
  auto write_failure = [&](const cv::Mat* expected, const cv::Mat* diff) {
    fs::create_directories(failure_dir(folder));
    std::string base = (failure_dir(folder) / name).string();
    cv::imwrite(base + ".actual.png", actual);
    if (expected) cv::imwrite(base + ".expected.png", *expected);
    if (diff) cv::imwrite(base + ".diff.png", *diff);
    return base;
  };
  if (!fs::exists(golden)) {
    std::string base = write_failure(nullptr, nullptr);
    return ::testing::AssertionFailure() << "missing golden " << golden << " (actual written to " << base
                                         << ".actual.png; create goldens only with HUDSIM_UPDATE_SNAPSHOTS=1)";
  }
  cv::Mat expected = cv::imread(golden.string(), cv::IMREAD_COLOR);
  if (expected.size() != actual.size() || expected.type() != actual.type()) {
    std::string base = write_failure(&expected, nullptr);
    return ::testing::AssertionFailure() << "snapshot " << name << ": size " << actual.cols << "x" << actual.rows
                                         << " differs from the golden's " << expected.cols << "x" << expected.rows
                                         << " (see " << base << ".*.png)";
  }
  cv::Mat diff(actual.size(), CV_8UC3, cv::Scalar::all(0));
  int differing = 0, fx = -1, fy = -1;
  cv::Vec3b fe, fa;
  for (int y = 0; y < actual.rows; ++y)
    for (int x = 0; x < actual.cols; ++x) {
      cv::Vec3b a = actual.at<cv::Vec3b>(y, x), e = expected.at<cv::Vec3b>(y, x);
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a[k]) - int(e[k])));
      if (d > kChannelTolerance) {
        if (differing++ == 0) fx = x, fy = y, fe = e, fa = a;
        diff.at<cv::Vec3b>(y, x) = {0, 0, 255};
      } else if (d > 0) {
        diff.at<cv::Vec3b>(y, x) = {0, static_cast<uchar>(std::min(255, 40 + 8 * d)), 0};
      }
    }
  if (differing <= kMaxDifferingPixels)
    return ::testing::AssertionSuccess() << differing << " pixels beyond tolerance";
  std::string base = write_failure(&expected, &diff);
  return ::testing::AssertionFailure()
         << "snapshot " << name << ": " << differing << " pixels differ by more than " << kChannelTolerance
         << " (allowed " << kMaxDifferingPixels << "); first at (" << fx << ", " << fy << "): expected BGR ("
         << int(fe[0]) << ", " << int(fe[1]) << ", " << int(fe[2]) << "), actual (" << int(fa[0]) << ", "
         << int(fa[1]) << ", " << int(fa[2]) << "); wrote " << base << ".{expected,actual,diff}.png";
}

}  // namespace hudsim::hud::testing
