// `hudsim play [SCENARIO]`: the trainee's real-time window (tools/play/play_window.h): the cabin
// view with the HUD on the windshield, keyboard and game controllers mapped by a controls file,
// sound, the motion platform; each finished attempt writes the report `hudsim run --report` writes.
#include <memory>

#include "engine/engine_text.h"
#include "tools/hudsim_commands.h"
#include "tools/play/play_window.h"
#include "tools/results/results_db.h"
#include "tools/scene_view.h"

namespace {

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  auto* sub = app.add_subcommand("play", "Play a scenario in a real-time window (default: the sand-moving task) with "
                                         "the keyboard, a game controller or a wheel; sound and motion platform");
  auto o = std::make_shared<hudsim::play::PlayOptions>();
  sub->add_option("SCENARIO", o->scenario, "Scenario file (default: content/scenarios/default.scenario)")
      ->check(CLI::ExistingFile);
  sub->add_option("--trainee", o->trainee, "The trainee's name (start and end screens, the report)")->capture_default_str();
  sub->add_option("--controls", o->controls, "Controls file mapping the devices (default: content/controls/default.controls)")
      ->check(CLI::ExistingFile);
  sub->add_option("--input-script", o->input_script,
                  "Drive the devices from a time-stamped script (tools/play/play_input_script.h) instead of the trainee");
  sub->add_option("--camera", o->camera, "The first camera: cabin, chase or top (C or F1-F3 switch it)")->capture_default_str();
  sub->add_option("--until,--duration", o->until, "End the attempt at this simulated time in s at the latest")
      ->check(hudsim::tools::number_in(1e-3, 86400.0));
  sub->add_option("--report", o->report, "Folder of each finished attempt's report")->capture_default_str();
  sub->add_option("--frame-size", o->frame_size, "Size WxH of the window and the scene")->capture_default_str();
  sub->add_option("--msaa", o->msaa,
                  "Samples per pixel of the scene: 1 (none), 2, 4 or 8; 0 (the default): 4 on a GPU, 1 on a software "
                  "rasteriser such as Mesa's llvmpipe, where 4 samples cost 2.5 times the frame")
      ->check(CLI::IsMember({0, 1, 2, 4, 8}))
      ->capture_default_str();
  sub->add_option("--fps", o->fps, "Most frames a second the window draws")->check(hudsim::tools::number_in(1.0, 240.0))
      ->capture_default_str();
  sub->add_option("--screenshot", o->screenshot, "Write the last frame of each attempt to this PNG (and its end screen "
                                                "to <name>_end.png)");
  auto* results_opt = sub->add_option("--results", o->results,
                                      "Store each finished attempt in this results database (SQLite; default when "
                                      "--trainee is given: $HUDSIM_RESULTS or ~/.local/share/hudsim/results.db)");
  auto* trainee_opt = sub->get_option("--trainee");
  sub->add_flag("--fullscreen", o->fullscreen, "Fill the screen");
  sub->add_flag("!--no-sound", o->sound, "No sound");
  sub->add_flag("!--no-motion", o->motion, "Send no motion-platform datagrams");
  return [sub, o, results_opt, trainee_opt]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    try {
      // As `hudsim run`: a named trainee's attempts are stored; the database is opened (and checked)
      // before the window opens, so a file that is not one fails at once (exit 2).
      if (results_opt->count() == 0 && (trainee_opt->count() > 0 || std::getenv("HUDSIM_RESULTS"))) {
        o->results = hudsim::results::default_results_path();
        if (o->results.empty())
          throw hudsim::results::ResultsError("no place for the results database: set HUDSIM_RESULTS or HOME, or give --results FILE");
      }
      if (!o->results.empty()) hudsim::results::ResultsDb check(o->results, hudsim::results::ResultsDb::Mode::kReadWrite);
      return hudsim::play::run_play(*o);
    } catch (const hudsim::results::ResultsError& e) {
      fmt::print(stderr, "hudsim play: error: {}\n", e.what());
      return 2;
    } catch (const hudsim::engine::TextError& e) {
      fmt::print(stderr, "{}\n", e.what());
      return 2;
    } catch (const hudsim::tools::SceneUnavailable& e) {
      fmt::print(stderr, "hudsim play: error: {}\n", e.what());
      return 2;
    } catch (const std::invalid_argument& e) {  // content diagnostics
      fmt::print(stderr, "{}", e.what());
      return 2;
    } catch (const std::runtime_error& e) {
      fmt::print(stderr, "hudsim play: error: {}\n", e.what());
      return 2;
    }
  };
});

}  // namespace
