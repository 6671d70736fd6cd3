// hudsim: run a scenario headless, simulate a mechanism, print model information, benchmark.
#include <CLI/CLI.hpp>
#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"hudsim: real-time multibody tractor simulator with a data-driven heads-up display"};
  app.require_subcommand(0, 1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::printf("hudsim: nothing to run yet\n");
  return 0;
}
