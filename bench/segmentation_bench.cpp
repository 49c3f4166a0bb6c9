// Speed of the whole `feature` segmentation (close boundaries, AGD, genus reduction, feature
// identification, patch creation) with the paper's parameters: on generated spheres with four arms
// of about 10k and 100k faces, and on the shared models when they are present. Counters: faces,
// feature regions, charts.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/shapes_protrusions.hpp"
#include "core/validation.hpp"
#include "segmenters/feature_segmenter.hpp"

namespace fa {
namespace {

void run(benchmark::State& state, const Mesh& mesh) {
  Segmentation segmentation;
  for (auto _ : state) segmentation = segment_by_features(mesh, {});
  state.counters["faces"] = mesh.num_faces();
  state.counters["regions"] = segmentation.diagnostics["regions"].get<int>();
  state.counters["charts"] = static_cast<double>(segmentation.charts.size());
}

void BM_SegmentSphereWithFourArms(benchmark::State& state) {
  shapes::SphereWithArmsOptions options;
  options.face_subdivisions = static_cast<int>(state.range(0));
  options.arm_width = 2 * (options.face_subdivisions / 8);
  run(state, shapes::sphere_with_four_arms(options).mesh);
}
// 20: about 10k faces; 64: about 110k.
BENCHMARK(BM_SegmentSphereWithFourArms)->ArgNames({"grid"})->Arg(20)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_SegmentSharedMesh(benchmark::State& state, const char* name) {
  const std::filesystem::path file = std::filesystem::path(FEATUREATLAS_SHARED_MESHES_DIR) / name;
  if (!std::filesystem::exists(file)) {
    state.SkipWithError("shared mesh not present");
    return;
  }
  run(state, load_mesh(file.string()).mesh);
}
BENCHMARK_CAPTURE(BM_SegmentSharedMesh, bunny, "bunny.obj")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SegmentSharedMesh, cow, "cow.off")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SegmentSharedMesh, dinosaur, "dinosaur_4k.obj")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SegmentSharedMesh, dragon, "dragon.obj")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SegmentSharedMesh, buddha, "buddha.obj")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SegmentSharedMesh, kitten_106k, "kitten_106k.obj")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SegmentSharedMesh, armadillo_86k, "armadillo_86k.obj")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
