// tools/last_resort.h, the last-resort handler of hudsim's, hudlint's and hudsnap's main() (issue 19):
// whatever escapes is reported with the program's name, what failed and a hint, and gives exit 2.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "tools/last_resort.h"

using hudsim::tools::run_guarded;

TEST(LastResort, OutOfMemoryIsNamedWithAHintAndExitTwo) {
  testing::internal::CaptureStderr();
  int code = run_guarded("hudlint", []() -> int { throw std::bad_alloc(); });
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("hudlint: error: out of memory"), std::string::npos) << err;
  EXPECT_NE(err.find("hudlint: hint: "), std::string::npos) << err;
}

TEST(LastResort, AnyExceptionIsReported) {
  testing::internal::CaptureStderr();
  int code = run_guarded("hudsnap", []() -> int { throw std::runtime_error("no frames"); });
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 2);
  EXPECT_NE(err.find("hudsnap: error: no frames"), std::string::npos) << err;
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_guarded("hudsim", []() -> int { throw 42; }), 2);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("hudsim: error: an unknown exception"), std::string::npos);
}

TEST(LastResort, TheBodysCodeIsReturned) {
  EXPECT_EQ(run_guarded("hudlint", [] { return 0; }), 0);
  EXPECT_EQ(run_guarded("hudlint", [] { return 1; }), 1);
}
