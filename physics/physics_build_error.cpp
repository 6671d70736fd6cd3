#include "physics/physics_build_error.h"

#include <fmt/format.h>

namespace hudsim::physics {

namespace {
std::string one_line(const dsl::BuildFinding& f) {
  if (f.where.line > 0) return fmt::format("{}:{}:{}: {}", f.where.file, f.where.line, f.where.column, f.message);
  if (!f.file.empty()) return fmt::format("{}: {}", f.file, f.message);
  return f.message;
}
}  // namespace

BuildError::BuildError(dsl::BuildFinding finding) : std::invalid_argument(one_line(finding)), finding_(std::move(finding)) {}

BuildError build_error(const dsl::SourceRef& where, std::string key, std::string message, std::string code) {
  dsl::BuildFinding f;
  f.code = std::move(code);
  f.where = where;
  f.key = std::move(key);
  f.message = std::move(message);
  return BuildError(std::move(f));
}

}  // namespace hudsim::physics
