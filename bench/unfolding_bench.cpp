// Speed of patch unfolding (paper §4): Floater's map, the `arap` initializer's start, one sweep
// and a full optimization of Green-Lagrange with the scaffold, per optimizer, on curved charts of
// about 10k and 100k faces (a height field over [0,2]² with a filled hole). Counters: GL mean E
// after (and, for the full runs, the Floater map's), sweeps. Optimizer 4 is projected-newton
// without its coarse-to-fine start, for comparison.

#include <benchmark/benchmark.h>

#include "metrics/atlas_stats.hpp"
#include "metrics/register.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/scaffold_parameterizer.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

// YAML of each optimizer; the last is projected-newton without its coarse-to-fine start.
// Label and configuration of each optimizer the benchmarks take by index.
struct BenchOptimizer {
  const char* label;
  const char* config;
};
const BenchOptimizer kOptimizers[] = {
    {"random-line-search", "random-line-search"},
    {"parallel-newton", "parallel-newton"},
    {"projected-newton", "projected-newton"},
    {"ceres", "ceres"},
    {"projected-newton (no coarse-to-fine)", "{name: projected-newton, coarse_to_fine_min_triangles: 0}"}};

// 71² · 2 = 10082 and 224² · 2 = 100352 faces.
const Chart& chart_with_faces(int faces) {
  static const Chart small = fixtures::wavy_patch_with_filled_hole(71);
  static const Chart large = fixtures::wavy_patch_with_filled_hole(224);
  return faces < 50000 ? small : large;
}

double gl_mean(const Chart& chart, const std::vector<Vec2>& uv) {
  return measure_stretch(std::vector<ChartUV>{ChartUV{chart, uv, {}}}).gl_mean_e;
}

YAML::Node optimizer_node(int index) {
  const YAML::Node node = YAML::Load(kOptimizers[index].config);
  if (node.IsMap()) return node;
  YAML::Node map;
  map["name"] = kOptimizers[index].config;
  return map;
}

std::unique_ptr<Optimizer> make_optimizer(int index, int max_sweeps) {
  register_solvers();
  YAML::Node node = optimizer_node(index);
  if (max_sweeps > 0) node["max_sweeps"] = max_sweeps;
  return OptimizerRegistry::instance().create(node, "optimizer");
}

void BM_Floater(benchmark::State& state) {
  const Chart& chart = chart_with_faces(static_cast<int>(state.range(0)));
  std::vector<Vec2> uv;
  for (auto _ : state) uv = floater_parameterization(chart.mesh, "bench");
  state.counters["faces"] = chart.mesh.num_faces();
  state.counters["gl_mean_E"] = gl_mean(chart, uv);
}
BENCHMARK(BM_Floater)->ArgName("faces")->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The `arap` initializer's whole start: LSCM, its embedding check, ARAP's 10 iterations and theirs.
void BM_ArapStart(benchmark::State& state) {
  const Chart& chart = chart_with_faces(static_cast<int>(state.range(0)));
  register_solvers();
  const auto parameterizer = ParameterizerRegistry::instance().create(
      YAML::Load("{name: scaffold, initializer: arap, optimizer: projected-newton}"), "parameterizer");
  std::vector<Vec2> uv;
  std::string used;
  for (auto _ : state)
    uv = static_cast<const ScaffoldParameterizer&>(*parameterizer).initial_map(chart, "bench", used);
  state.SetLabel(used);
  state.counters["gl_mean_E"] = gl_mean(chart, uv);
}
BENCHMARK(BM_ArapStart)->ArgName("faces")->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OneSweep(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const Chart& chart = chart_with_faces(static_cast<int>(state.range(1)));
  const UnfoldingDomain start =
      make_unfolding_domain(chart, floater_parameterization(chart.mesh, "bench"), ScaffoldOptions{}, "bench");
  const auto optimizer = make_optimizer(index, 1);
  register_metrics();
  const auto metric = StretchMetricRegistry::instance().create(YAML::Node("green-lagrange"), "metric");
  Progress quiet;
  for (auto _ : state) {
    state.PauseTiming();
    UnfoldingDomain domain = start;
    state.ResumeTiming();
    optimizer->optimize(domain, *metric, 1, quiet);
    benchmark::DoNotOptimize(domain.uv.data());
  }
  state.SetLabel(kOptimizers[index].label);
}
// projected-newton without its coarse start (index 4): with it, "one sweep" would include the
// whole coarse level's optimization.
BENCHMARK(BM_OneSweep)
    ->ArgNames({"optimizer", "faces"})
    ->ArgsProduct({{0, 1, 4, 3}, {10000, 100000}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_FullOptimization(benchmark::State& state) {
  const int index = static_cast<int>(state.range(0));
  const Chart& chart = chart_with_faces(static_cast<int>(state.range(1)));
  register_solvers();
  YAML::Node node;
  node["name"] = "scaffold";
  node["metric"] = "green-lagrange";
  node["optimizer"] = optimizer_node(index);
  const auto parameterizer = ParameterizerRegistry::instance().create(node, "parameterizer");
  Progress quiet;
  ChartUV result;
  OptimizationReport report;
  for (auto _ : state)
    result = static_cast<const ScaffoldParameterizer&>(*parameterizer).parameterize(chart, "bench", 1, quiet, report);
  state.SetLabel(kOptimizers[index].label);
  state.counters["gl_mean_E"] = gl_mean(chart, result.uv);
  state.counters["sweeps"] = report.sweeps;
}
// The paper's optimizer needs minutes on the 100k chart; it is measured on the 10k one only.
BENCHMARK(BM_FullOptimization)
    ->ArgNames({"optimizer", "faces"})
    ->Args({0, 10000})
    ->ArgsProduct({{1, 2, 3, 4}, {10000, 100000}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
