// Speed of the image-based error (Zhang et al. 2005, section 6.1) on a 100k-face model: a uv sphere
// of 224 x 224 quads (100,352 faces) with a latitude-longitude atlas, 20 dodecahedron views at
// 512^2, textures 64..512, 200k surface samples. The figures are reported as counters.

#include <benchmark/benchmark.h>

#include "core/shapes.hpp"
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

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
