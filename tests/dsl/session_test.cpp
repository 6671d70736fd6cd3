// Session: reading files. An import or a root file that is a folder, a device or larger than the
// content size limit is named as such (never "not found"), and nothing is read unbounded.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "dsl/dsl.h"

namespace fs = std::filesystem;
using namespace hudsim::dsl;

namespace {

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("hudsim_session_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string lint_text(Session& s) { return s.diags.render_text(); }

TEST(Session, ImportOfAFolderOrADeviceSaysWhatItIs) {
  const fs::path hud = scratch("a.hud");
  std::ofstream(hud) << "hudsim 1 hud\nimport \"/dev/zero\"\nimport \"" << fs::temp_directory_path().string()
                     << "\"\nhud \"x\" { }\n";
  Session s;
  const auto t0 = std::chrono::steady_clock::now();
  s.load(hud.string());
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2));  // /dev/zero is never read
  const std::string out = lint_text(s);
  EXPECT_NE(out.find("a.hud:2:8: error[E056]: imported file '/dev/zero' is not a regular file (a device, a pipe or a socket)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("error[E056]: imported file '" + fs::path(fs::temp_directory_path()).lexically_normal().string() +
                     "' is a folder, not a file"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("not found"), std::string::npos) << out;
}

TEST(Session, AFileOverTheSizeLimitIsRefusedUnread) {
  const fs::path big = scratch("big.machine");
  { std::ofstream(big) << "hudsim 1 machine\n"; }
  fs::resize_file(big, kMaxFileSize + 1);  // sparse: nothing is written
  Session s;
  EXPECT_LT(s.load(big.string()), 0);
  EXPECT_NE(lint_text(s).find("error[E001]: cannot read file '" + big.string() + "': it is 64.0 MB, larger than the limit of 64 MB "
                              "for a content file"),
            std::string::npos)
      << lint_text(s);
  std::string text, why;
  EXPECT_FALSE(s.read_file(big.string(), text, &why));
  EXPECT_TRUE(text.empty());
  fs::resize_file(big, kMaxFileSize);  // at the limit: read
  EXPECT_TRUE(s.read_file(big.string(), text, &why)) << why;
  EXPECT_EQ(text.size(), kMaxFileSize);
  fs::remove(big);
}

TEST(Session, AFolderAsTheRootFileIsNamed) {
  Session s;
  EXPECT_LT(s.load(fs::temp_directory_path().string()), 0);
  EXPECT_NE(lint_text(s).find("error[E001]: cannot read file '" + fs::temp_directory_path().lexically_normal().string() +
                              "': it is a folder, not a file"),
            std::string::npos)
      << lint_text(s);
}

}  // namespace
