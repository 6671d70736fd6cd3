// Modules opened on first use (hud/image/lazy_module.h): the build's modules are found and their
// entry points resolve; a module that is not there, or lacks the symbol, is a clear error naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "hud/image/lazy_module.h"

using hudsim::image::LazyModule;

namespace {

std::string thrown_by(const LazyModule& m, const char* symbol) {
  try {
    m.symbol(symbol);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LazyModule, TheBuildsModulesResolve) {
  const std::filesystem::path lib = std::filesystem::path(HUDSIM_BUILD_DIR) / "lib";
  for (const auto& [file, entry] : {std::pair{"hudsim_imgcodecs.so", "hudsim_image_read"},
                                    std::pair{"hudsim_ode.so", "hudsim_ode_api"},
                                    std::pair{"hudsim_assimp.so", "hudsim_mesh_api"}}) {
    const LazyModule m(file, (lib / file).string());
    EXPECT_NE(m.symbol(entry), nullptr) << file;
    EXPECT_EQ(std::filesystem::canonical(m.path()).parent_path(), std::filesystem::canonical(lib)) << file;
  }
}

TEST(LazyModule, AMissingModuleOrSymbolIsAnErrorNamingIt) {
  const LazyModule missing("hudsim_no_such_module.so", "/nonexistent/hudsim_no_such_module.so");
  const std::string why = thrown_by(missing, "anything");
  EXPECT_NE(why.find("cannot load the module /nonexistent/hudsim_no_such_module.so"), std::string::npos) << why;
  EXPECT_NE(thrown_by(missing, "anything"), "");  // and again, without retrying forever
  const std::filesystem::path codecs = std::filesystem::path(HUDSIM_BUILD_DIR) / "lib" / "hudsim_imgcodecs.so";
  const LazyModule present("hudsim_imgcodecs.so", codecs.string());
  const std::string no_symbol = thrown_by(present, "hudsim_not_a_symbol");
  EXPECT_NE(no_symbol.find("has no hudsim_not_a_symbol"), std::string::npos) << no_symbol;
}

}  // namespace
