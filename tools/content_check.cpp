#include "tools/content_check.h"

#include <fmt/format.h>

#include <cstdio>

#include "hud/hud_raster.h"
#include "physics/machine/machine.h"
#include "physics/physics_build_error.h"

namespace hudsim::tools {

namespace {

// An image of the HUD or the scenario that could not be drawn, at the entry's `image` key.
void check_image(const std::string& path, dsl::SourceRef where, const std::string& owner,
                 std::vector<dsl::BuildFinding>& out) {
  if (path.empty()) return;
  const std::string why = hud::image_problem(path);
  if (why.empty()) return;
  dsl::BuildFinding f;
  f.code = "E044";
  f.where = std::move(where);
  f.key = "image";
  f.message = fmt::format("{}: cannot read the image '{}': {}", owner, path, why);
  f.help = "give a PNG (with alpha) or another image file OpenCV reads";
  out.push_back(std::move(f));
}

void build_check(const dsl::Session&, const dsl::ContentTree& tree, int, std::vector<dsl::BuildFinding>& out) {
  const bool has_world = tree.world_file >= 0;
  try {
    if (tree.machine_file >= 0 && !tree.machine.mechanism.empty())
      physics::check_machine(tree.machine, has_world ? tree.world : dsl::WorldDesc{});
    else if (has_world)
      physics::check_world(tree.world);
  } catch (const std::exception& e) {
    out.push_back(finding_of(e));
  }
  if (tree.hud_file >= 0)
    for (const auto& g : tree.hud.gauges) {
      const dsl::SourceRef at{g.file, g.line, g.column};
      if (const auto* im = std::get_if<dsl::ImageDesc>(&g.body)) check_image(im->path, at, "gauge '" + g.name + "'", out);
      if (const auto* b = std::get_if<dsl::BannerDesc>(&g.body)) check_image(b->image, at, "gauge '" + g.name + "'", out);
    }
  if (tree.scenario_file >= 0) {
    for (const auto& b : tree.scenario.breakdowns)
      check_image(b.image, {b.pos.file, b.pos.line, b.pos.column}, "breakdown '" + b.name + "'", out);
    for (const auto& a : tree.scenario.alarms)
      check_image(a.image, {a.pos.file, a.pos.line, a.pos.column}, "alarm '" + a.name + "'", out);
  }
}

}  // namespace

dsl::BuildFinding finding_of(const std::exception& e) {
  if (const auto* b = dynamic_cast<const physics::BuildError*>(&e)) return b->finding();
  return dsl::finding_from_message(e.what(), "E046");
}

dsl::CheckOptions content_checks() {
  dsl::CheckOptions o;
  o.build = &build_check;
  return o;
}

std::string render_refusal(const dsl::Session& session, std::string_view program, const std::string& path) {
  const int errors = session.diags.error_count();
  return session.diags.render_text() + fmt::format("{}: {} error{} in {} (hudlint reports the same)\n", program, errors,
                                                   errors == 1 ? "" : "s", path);
}

bool print_if_errors(const dsl::Session& session, std::string_view program, const std::string& path) {
  if (!session.diags.has_errors()) return true;
  std::fputs(render_refusal(session, program, path).c_str(), stderr);
  return false;
}

bool load_checked(dsl::Session& session, const std::string& path, dsl::ContentTree& tree, std::string_view program) {
  const int index = dsl::load_and_check(session, path, tree, content_checks());
  if (index < 0 && !session.diags.has_errors())
    session.diags.error("E001", {}, fmt::format("cannot read file '{}'", path)).file = path;
  return print_if_errors(session, program, path);
}

}  // namespace hudsim::tools
