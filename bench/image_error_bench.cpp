// Speed of the quality measures on uv spheres with a latitude-longitude atlas. The image-based
// error (Zhang et al. 2005, section 6.1) on 224 x 224 quads (100,352 faces), 20 dodecahedron views
// at 512^2, textures 64..512, 200k surface samples; the stretch figures of every default metric
// (what `unwrap` reports as "stretch") at 100k and 1.7M faces. The figures are reported as counters.

#include <benchmark/benchmark.h>

#include "core/shapes.hpp"
#include "metrics/atlas_stats.hpp"
#include "metrics/image_error.hpp"
#include "tests/atlas_fixtures.hpp"

namespace fa {
namespace {

void BM_ImageError(benchmark::State& state) {
  const Mesh sphere = shapes::uv_sphere(224, 224);
  std::vector<Vec2> uv;
  std::vector<Face> uv_faces;
  fixtures::latitude_longitude_atlas(sphere, uv, uv_faces);
  ImageErrorOptions options;
  options.image_size = static_cast<int>(state.range(0));
  Progress quiet;
  ImageErrorReport report;
  for (auto _ : state) report = measure_image_error(sphere, uv, uv_faces, options, quiet);
  state.counters["faces"] = sphere.num_faces();
  for (const ImageErrorAtSize& s : report.sizes) {
    state.counters["rms" + std::to_string(s.size)] = s.rendered_rms;
    state.counters["peers" + std::to_string(s.size)] = s.surface_rms;
  }
}
BENCHMARK(BM_ImageError)->ArgNames({"image"})->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MeasureStretch(benchmark::State& state) {
  const int quads = static_cast<int>(state.range(0));
  const Mesh sphere = shapes::uv_sphere(quads, quads);
  std::vector<Vec2> uv;
  std::vector<Face> uv_faces;
  fixtures::latitude_longitude_atlas(sphere, uv, uv_faces);
  const std::vector<int> face_chart(sphere.faces.size(), 0);
  AtlasStretchStats stats;
  for (auto _ : state) stats = measure_stretch(sphere, uv, uv_faces, face_chart);
  state.counters["faces"] = sphere.num_faces();
  state.counters["gl_mean_E"] = stats.gl_mean_e;
}
// 224² · 2 = 100,352 and 922² · 2 = 1,700,168 faces.
BENCHMARK(BM_MeasureStretch)->ArgNames({"quads"})->Arg(224)->Arg(922)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
