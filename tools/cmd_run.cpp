// `hudsim run`: run the engine headless or paced in real time, from the built-in driver or an input
// file, optionally recording the controls of every step.
#include <memory>

#include "tools/hudsim_commands.h"
#include "tools/hudsim_engine_job.h"

namespace {

const bool registered = hudsim::tools::register_command([](CLI::App& app) -> hudsim::tools::CommandRun {
  auto* sub = app.add_subcommand("run", "Run the machine and world of a scenario (default: the tractor in the sand "
                                        "yard) driven by an input file; print what it did, the timing summary and "
                                        "the final state hash");
  auto job = std::make_shared<hudsim::tools::EngineJob>();
  sub->add_option("--duration", job->duration, "Simulated time in s")
      ->check(hudsim::tools::number_in(1e-3, 86400.0))
      ->capture_default_str();
  sub->add_flag("--realtime", job->realtime, "Pace every step to real time (default: as fast as possible)");
  sub->add_option("SCENARIO", job->scenario, "Scenario file whose machine and world run")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  sub->add_option("--input", job->input, "Input file (CSV 't,<control>,...'; see engine/engine_input.h)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  sub->add_option("--record", job->record, "Write the controls of every step to this recording file");
  sub->add_option("--signals", job->signals, "Write every signal as CSV to this file");
  sub->add_option("--signal-rate", job->signal_rate, "Sampling rate of --signals in Hz")
      ->check(hudsim::tools::number_in(0.01, 1000.0))
      ->capture_default_str();
  return [sub, job]() -> std::optional<int> {
    if (!sub->parsed()) return std::nullopt;
    try {
      return hudsim::tools::run_engine_job(*job);
    } catch (const hudsim::engine::TextError& e) {
      fmt::print(stderr, "{}\n", e.what());
      return 2;
    } catch (const std::invalid_argument& e) {  // content diagnostics
      fmt::print(stderr, "{}", e.what());
      return 2;
    } catch (const std::runtime_error& e) {  // the machine cannot be assembled
      fmt::print(stderr, "hudsim: error: {}\n", e.what());
      return 2;
    }
  };
});

}  // namespace
