// Speed of the grid packer (Zhang et al. 2005, section 5): 50 assorted charts on a 1024^2 canvas,
// with the default gutter, rotations and uniform texel density; and the packing efficiency on the
// paper's models (../shared/meshes), charts made by the segmenter and parameterizer that the
// built-in configs/paper.yaml names (BM_PaperModel times the whole unwrap, once; `pack_s` is the
// packing stage alone). Efficiencies are counters.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "apps/pipeline/default_config.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/options.hpp"
#include "solvers/pack/grid_packer.hpp"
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

void BM_PaperModel(benchmark::State& state, const std::string& file) {
  const std::string path = std::string(FEATUREATLAS_SHARED_MESHES_DIR) + "/" + file;
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("the shared meshes are not here");
    return;
  }
  UnwrapOptions options;
  options.config = YAML::Load(std::string(kDefaultConfigYaml));
  apply_override(options.config, "packer.name=grid");
  apply_override(options.config, "quality.image_error.enabled=false");
  Progress quiet;
  Atlas atlas;
  for (auto _ : state) atlas = unwrap_file(path, options, quiet);
  const nlohmann::json& packing = atlas.report["packing"];
  state.counters["charts"] = atlas.report["charts"].get<double>();
  state.counters["efficiency"] = packing["efficiency"].get<double>();
  state.counters["efficiency_rect"] = packing["efficiency_bounding_rectangle"].get<double>();
  state.counters["pack_s"] = atlas.report["stage_seconds"]["pack"].get<double>();
  state.SetLabel(atlas.report["plugins"]["segmenter"].get<std::string>() + " + " +
                 atlas.report["plugins"]["parameterizer"].get<std::string>());
}
BENCHMARK_CAPTURE(BM_PaperModel, bunny, std::string("bunny.obj"))->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_PaperModel, cow, std::string("cow.off"))->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_PaperModel, dinosaur_4k, std::string("dinosaur_4k.obj"))
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_PaperModel, dragon, std::string("dragon.obj"))->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_PaperModel, buddha, std::string("buddha.obj"))->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
