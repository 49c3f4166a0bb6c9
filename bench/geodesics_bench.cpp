// Speed of geodesic distances and AGD (Zhang et al. 2005, section 3.1) on the shared meshes from
// 10k to 106k faces: one fast-marching / heat-method source (solver built once, as AGD uses it),
// the per-mesh setup of each backend, and full AGD_2 with the default source count (setup,
// farthest-point sampling and all sources) on 1 and 2 threads. Meshes are read once through
// load_mesh; when the shared set is absent (a fresh clone) the benchmarks report an error and
// skip. Results and the command line are in bench/README.md.

#include <benchmark/benchmark.h>

#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <tbb/global_control.h>

#include "core/agd.hpp"
#include "core/fast_marching.hpp"
#include "core/heat_method.hpp"
#include "core/validation.hpp"

namespace fa {
namespace {

const char* const kMeshes[] = {"bunny.obj",         "kitten.off",      "dino_48k.off",
                               "nefertiti_70k.obj", "dragon_100k.ply", "kitten_106k.obj"};

// Meshes and solvers are built on first use and kept for the whole run.
const Mesh* shared_mesh(const std::string& file) {
  static std::map<std::string, std::unique_ptr<Mesh>> cache;
  auto& slot = cache[file];
  if (!slot) {
    const std::string path = std::string(FEATUREATLAS_SHARED_MESHES_DIR) + "/" + file;
    if (!std::filesystem::exists(path)) return nullptr;
    slot = std::make_unique<Mesh>(load_mesh(path).mesh);
  }
  return slot.get();
}

const GeodesicSolver& cached_solver(const std::string& file, GeodesicBackend backend) {
  static std::map<std::pair<std::string, GeodesicBackend>, std::unique_ptr<GeodesicSolver>> cache;
  auto& slot = cache[{file, backend}];
  if (!slot) slot = make_geodesic_solver(*shared_mesh(file), backend);
  return *slot;
}

void add_counters(benchmark::State& state, const Mesh& mesh) {
  state.counters["faces"] = mesh.num_faces();
  state.counters["vertices"] = mesh.num_vertices();
}

void one_source(benchmark::State& state, const std::string& file, GeodesicBackend backend) {
  const Mesh* mesh = shared_mesh(file);
  if (!mesh) return state.SkipWithError("shared meshes not found");
  const GeodesicSolver& solver = cached_solver(file, backend);
  int source = 0;
  for (auto _ : state) {
    const int sources[] = {source};
    benchmark::DoNotOptimize(solver.distances(sources).data());
    source = (source + 7919) % mesh->num_vertices();  // a different part of the mesh each time
  }
  add_counters(state, *mesh);
}

void setup(benchmark::State& state, const std::string& file, GeodesicBackend backend) {
  const Mesh* mesh = shared_mesh(file);
  if (!mesh) return state.SkipWithError("shared meshes not found");
  for (auto _ : state) benchmark::DoNotOptimize(make_geodesic_solver(*mesh, backend).get());
  add_counters(state, *mesh);
}

void agd(benchmark::State& state, const std::string& file, GeodesicBackend backend) {
  const Mesh* mesh = shared_mesh(file);
  if (!mesh) return state.SkipWithError("shared meshes not found");
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  AgdOptions options;
  options.backend = backend;
  // The process CPU time (all threads): on this shared machine wall time also counts waiting for
  // a core, so both are reported.
  const std::clock_t start = std::clock();
  for (auto _ : state) benchmark::DoNotOptimize(average_geodesic_distance(*mesh, options).data());
  state.counters["process_cpu_ms"] =
      1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / static_cast<double>(state.iterations());
  add_counters(state, *mesh);
  state.counters["sources"] = options.sources;
}

void register_all() {
  for (const GeodesicBackend backend : {GeodesicBackend::FastMarching, GeodesicBackend::Heat}) {
    const std::string name(geodesic_backend_name(backend));
    for (const char* file : kMeshes) {
      benchmark::RegisterBenchmark(("OneSource/" + name + "/" + file).c_str(), one_source, file, backend)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("Setup/" + name + "/" + file).c_str(), setup, file, backend)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(3);
      benchmark::RegisterBenchmark(("Agd/" + name + "/" + file).c_str(), agd, file, backend)
          ->ArgName("threads")
          ->Arg(1)
          ->Arg(2)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1)
          ->UseRealTime();
    }
  }
}

}  // namespace
}  // namespace fa

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  fa::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
