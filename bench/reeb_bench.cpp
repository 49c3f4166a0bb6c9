// Embedded Reeb graph construction (region growing with the eq. 8 filter and arc paths) and genus
// reduction, on AGD of generated tori of about 10k and 100k faces.

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "core/agd.hpp"
#include "core/reeb_graph.hpp"
#include "core/shapes.hpp"
#include "segmenters/genus_reduction.hpp"

namespace {

struct Fixture {
  fa::Mesh mesh;
  std::vector<double> agd;
};

// A torus with about `faces` faces (tube ratio 2:1 in segments) and its AGD, built once per size.
const Fixture& torus_fixture(int faces) {
  static std::map<int, Fixture> cache;
  auto it = cache.find(faces);
  if (it == cache.end()) {
    const int tube = static_cast<int>(std::lround(std::sqrt(faces / 4.0)));
    Fixture fixture;
    fixture.mesh = fa::shapes::torus(2.0, 0.6, 2 * tube, tube);
    fixture.agd = fa::average_geodesic_distance(fixture.mesh);
    it = cache.emplace(faces, std::move(fixture)).first;
  }
  return it->second;
}

void BM_ReebGraph(benchmark::State& state) {
  const Fixture& fixture = torus_fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const fa::ReebGraph graph = fa::build_reeb_graph(fixture.mesh, fixture.agd);
    benchmark::DoNotOptimize(graph.nodes.data());
  }
  state.counters["faces"] = fixture.mesh.num_faces();
  state.counters["faces/s"] = benchmark::Counter(static_cast<double>(fixture.mesh.num_faces()) * state.iterations(),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReebGraph)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ReebGraphWithoutPaths(benchmark::State& state) {
  const Fixture& fixture = torus_fixture(static_cast<int>(state.range(0)));
  fa::ReebGraphOptions options;
  options.embed_paths = false;
  for (auto _ : state) {
    const fa::ReebGraph graph = fa::build_reeb_graph(fixture.mesh, fixture.agd, options);
    benchmark::DoNotOptimize(graph.nodes.data());
  }
}
BENCHMARK(BM_ReebGraphWithoutPaths)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_GenusReduction(benchmark::State& state) {
  const Fixture& fixture = torus_fixture(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const fa::TrackedMesh reduced = fa::reduce_genus(fa::TrackedMesh::from_input(fixture.mesh), fixture.agd);
    benchmark::DoNotOptimize(reduced.mesh.faces.data());
  }
}
BENCHMARK(BM_GenusReduction)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
