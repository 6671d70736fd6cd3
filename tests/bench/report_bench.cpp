// The instructor's report of a long run (tools/report/run_report.h): write_report of a synthetic
// 10-minute run (6,000 rows of 40 signals at 10 Hz, 461,538 step times of 1.3 ms) into a folder:
// summary.json, signals.csv, the plots and report.html. Budget: well under 2 s (a run's end must
// not keep the trainee waiting). BM_SignalsCsvTenMinutes is the CSV alone, the largest part.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "tests/report/report_fixture.h"

namespace {

using hudsim::report::testing::make_report;

void BM_WriteReportTenMinutes(benchmark::State& state) {
  const hudsim::report::RunReport r = make_report(6000, 34, 461538);
  const auto dir = std::filesystem::temp_directory_path() / "hudsim_report_bench";
  for (auto _ : state) benchmark::DoNotOptimize(hudsim::report::write_report(r, dir.string()));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WriteReportTenMinutes)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SignalsCsvTenMinutes(benchmark::State& state) {
  const hudsim::report::RunReport r = make_report(6000, 34, 461538);
  for (auto _ : state) benchmark::DoNotOptimize(hudsim::report::signals_csv(r));
}
BENCHMARK(BM_SignalsCsvTenMinutes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
