// Speed of the grid packer (Zhang et al. 2005, section 5): 50 assorted charts on a 1024^2 canvas,
// with the default gutter, rotations and uniform texel density. The packing efficiency is reported
// as a counter.

#include <benchmark/benchmark.h>

#include "solvers/grid_packer.hpp"
#include "tests/packing_fixtures.hpp"

namespace fa {
namespace {

void BM_GridPacker(benchmark::State& state) {
  const std::vector<ChartUV> input = fixtures::assorted_charts(static_cast<int>(state.range(0)));
  GridPackerOptions options;
  options.resolution = static_cast<int>(state.range(1));
  options.mirroring = state.range(2) != 0;
  Progress quiet;
  nlohmann::json report;
  for (auto _ : state) {
    std::vector<ChartUV> charts = input;
    report = pack_charts_on_grid(charts, options, quiet);
    benchmark::DoNotOptimize(charts.data());
  }
  state.counters["efficiency"] = report["efficiency"].get<double>();
  state.counters["efficiency_rect"] = report["efficiency_bounding_rectangle"].get<double>();
  state.counters["attempts"] = report["scale_attempts"].get<double>();
}
BENCHMARK(BM_GridPacker)
    ->ArgNames({"charts", "resolution", "mirroring"})
    ->Args({50, 1024, 0})
    ->Args({50, 1024, 1})
    ->Args({200, 1024, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
