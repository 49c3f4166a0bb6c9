// Embedded Reeb graph construction (region growing with the eq. 8 filter and arc paths) and genus
// reduction, on AGD of generated tori of about 10k and 100k faces, and genus reduction on every
// shared mesh of genus > 0 (skipped when the shared set is absent), with the figures of
// the cuts as counters: genus, cuts, total cut length / sqrt(surface area).

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "core/agd.hpp"
#include "core/reeb_graph.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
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

// The shared meshes of genus > 0 (MANIFEST.md): closed ones, then the open ones (reduce_genus
// fills their holes first; hand_zero_area.obj is open once its zero-area faces are dropped).
const std::vector<std::string> kSharedGenusMeshes = {
    "tiny_torus.obj",  "torus.obj",       "double_torus.obj", "3holes.off",     "eight.off",
    "knot.obj",        "dragon.obj",      "buddha.obj",       "fertility.off",  "kitten.off",
    "rocker_arm.obj",  "plate_holes.stl", "kitten_106k.obj",  "featuretype.stl", "eight_hole.off",
    "hand_zero_area.obj"};

void BM_GenusReductionSharedMesh(benchmark::State& state) {
  const std::filesystem::path path =
      std::filesystem::path(FEATUREATLAS_SHARED_MESHES_DIR) / kSharedGenusMeshes[state.range(0)];
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("no shared meshes");
    return;
  }
  state.SetLabel(kSharedGenusMeshes[state.range(0)]);
  const fa::Mesh mesh = fa::load_mesh(path.string()).mesh;
  const std::vector<double> agd = fa::average_geodesic_distance(mesh);
  fa::GenusReductionReport report;
  for (auto _ : state) {
    const fa::TrackedMesh reduced = fa::reduce_genus(fa::TrackedMesh::from_input(mesh), agd, {}, &report);
    benchmark::DoNotOptimize(reduced.mesh.faces.data());
  }
  double length = 0.0;
  int basis_loop_cycles = 0, tree_cotree_loops = 0, shortened = 0;
  for (const fa::GenusCut& cut : report.cuts) {
    length += cut.length;
    basis_loop_cycles += cut.from_fronts ? 0 : 1;
    tree_cotree_loops += cut.basis_from_reeb_graph ? 0 : 1;
    shortened += cut.shortened ? 1 : 0;
  }
  state.counters["faces"] = mesh.num_faces();
  state.counters["genus"] = report.initial_genus.empty() ? 0 : report.initial_genus[0];
  state.counters["cuts"] = static_cast<double>(report.cuts.size());
  state.counters["cut_length/sqrt(area)"] = length / std::sqrt(fa::surface_area(mesh));
  state.counters["cycles_from_basis_loop"] = basis_loop_cycles;
  state.counters["basis_loops_from_tree_cotree"] = tree_cotree_loops;
  state.counters["cycles_shortened"] = shortened;
}
BENCHMARK(BM_GenusReductionSharedMesh)
    ->DenseRange(0, static_cast<int>(kSharedGenusMeshes.size()) - 1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
