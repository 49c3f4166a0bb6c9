// Speed of loading and validating meshes (read by the project's readers, triangulate, repair),
// and of the baseline pipeline on the bundled bunny: disk-cut, floater, shelf.

#include <benchmark/benchmark.h>

#include <cstdlib>

#include <yaml-cpp/yaml.h>

#include "apps/pipeline/pipeline.hpp"
#include "core/mesh_io.hpp"
#include "core/validation.hpp"

namespace fa {
namespace {

const std::string kBunny = std::string(FEATUREATLAS_DATA_DIR) + "/bunny.obj";

void BM_ReadPolygonSoup(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(read_polygon_soup(kBunny).polygons.size());
}
BENCHMARK(BM_ReadPolygonSoup)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ValidateAndRepair(benchmark::State& state) {
  const PolygonSoup soup = read_polygon_soup(kBunny);
  for (auto _ : state) benchmark::DoNotOptimize(validate_and_repair(soup).mesh.faces.size());
  state.counters["faces"] = static_cast<double>(soup.polygons.size());
}
BENCHMARK(BM_ValidateAndRepair)->Unit(benchmark::kMillisecond)->UseRealTime();

// A large mesh of the user's (for example a subdivided kitten from bench/scale.sh), read and
// validated as `unwrap` does: FEATUREATLAS_BENCH_MESH=path mesh_io_bench.
void BM_LoadLargeMesh(benchmark::State& state) {
  const char* path = std::getenv("FEATUREATLAS_BENCH_MESH");
  if (!path) {
    state.SkipWithError("set FEATUREATLAS_BENCH_MESH to a mesh file");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(load_mesh(path).mesh.faces.size());
}
BENCHMARK(BM_LoadLargeMesh)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_UnwrapBaseline(benchmark::State& state) {
  UnwrapOptions options;
  options.config = YAML::Load(
      "segmenter: disk-cut\nparameterizer: floater\npacker: shelf\nquality: {image_error: {enabled: false}}\n");
  Progress quiet;
  for (auto _ : state) benchmark::DoNotOptimize(unwrap_file(kBunny, options, quiet).uv.size());
}
BENCHMARK(BM_UnwrapBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
