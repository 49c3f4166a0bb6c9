#include "metrics/image_error.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <tuple>
#include <utility>

#include "core/errors.hpp"
#include "metrics/checker_signal.hpp"
#include "metrics/texture_bake.hpp"
#include "metrics/view_render.hpp"

namespace fa {
namespace {

struct SurfaceSample {
  int face = 0;
  Vec3 barycentric;
};

//! Area-uniform samples: a face by its share of the area, then a uniform point in it.
std::vector<SurfaceSample> sample_surface(const Mesh& mesh, int count, std::uint64_t seed) {
  std::vector<double> cumulative(mesh.faces.size());
  double total = 0.0;
  for (int f = 0; f < mesh.num_faces(); ++f) cumulative[f] = total += face_area(mesh, f);
  std::vector<SurfaceSample> samples;
  if (!(total > 0.0)) return samples;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  samples.reserve(count);
  for (int s = 0; s < count; ++s) {
    const double pick = unit(random) * total;
    const int face = static_cast<int>(
        std::min<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
                         cumulative.size() - 1));
    const double r1 = std::sqrt(unit(random)), r2 = unit(random);
    samples.push_back({face, Vec3(1.0 - r1, r1 * (1.0 - r2), r1 * r2)});
  }
  return samples;
}

Vec3 point_on(const Mesh& mesh, int face, const Vec3& w) {
  const Face& f = mesh.faces[face];
  return w[0] * mesh.positions[f[0]] + w[1] * mesh.positions[f[1]] + w[2] * mesh.positions[f[2]];
}

Vec2 uv_on(const std::vector<Vec2>& uv, const std::vector<Face>& uv_faces, int face, const Vec3& w) {
  const Face& f = uv_faces[face];
  return w[0] * uv[f[0]] + w[1] * uv[f[1]] + w[2] * uv[f[2]];
}

double squared_distance(const Vec3& a, const Vec3& b) {
  return (a - b).squaredNorm() / 3.0;
}

double chart_uv_area(const std::vector<Vec2>& uv, const std::vector<Face>& uv_faces) {
  double area = 0.0;
  for (const Face& f : uv_faces) {
    const Vec2 e1 = uv[f[1]] - uv[f[0]], e2 = uv[f[2]] - uv[f[0]];
    area += 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
  }
  return area;
}

//! The frame and texture size that put size² texels on the charts (TexelBudget::TexelDensity).
//! The frame starts at the corner of the UV bounding box and its texel side is tied to the chart
//! area, so a uniformly scaled and moved layout gets the same texel grid relative to its charts.
std::pair<UvFrame, int> texel_density_frame(const std::vector<Vec2>& uv, double chart_area, int size) {
  const UvFrame box = UvFrame::bounding_square(uv);
  const double texel = std::sqrt(chart_area) / size;
  const double texels = std::ceil(box.side / texel);
  if (!(texels <= kMaxNormalizedTextureSize))
    throw InputError("image error: size " + std::to_string(size) + " at equal texel density needs " +
                     std::to_string(static_cast<long long>(std::min(texels, 1e15))) +
                     " texels per side (the charts cover too little of their bounding square); at most " +
                     std::to_string(kMaxNormalizedTextureSize));
  const int texture_size = std::max(1, static_cast<int>(texels));
  return {UvFrame{box.origin, texture_size * texel}, texture_size};
}

}  // namespace

double colour_distance(const Vec3& a, const Vec3& b) {
  return std::sqrt(squared_distance(a, b));
}

double percent_difference(double error, double reference) {
  return 100.0 * (error - reference) / reference;
}

nlohmann::json ImageErrorReport::to_json() const {
  nlohmann::json json = {{"views", views},
                         {"image_size", image_size},
                         {"surface_samples", surface_samples},
                         {"mean_visibility", mean_visibility}};
  const bool normalized = normalize != TexelBudget::None;
  if (normalized) json["normalize"] = "texel-density";
  nlohmann::json per_size = nlohmann::json::object();
  for (const ImageErrorAtSize& s : sizes) {
    nlohmann::json& at = per_size[std::to_string(s.size)];
    at = {{"rendered_rms", s.rendered_rms},
          {"rendered_sum", s.rendered_sum},
          {"visibility_weighted", s.visibility_weighted},
          {"surface_rms", s.surface_rms}};
    if (normalized) at["texture_size"] = s.texture_size;
  }
  json["sizes"] = per_size;
  return json;
}

ImageErrorReport measure_image_error(const Mesh& mesh, const std::vector<Vec2>& uv,
                                     const std::vector<Face>& uv_faces, const ImageErrorOptions& options,
                                     Progress& progress) {
  if (mesh.faces.empty()) throw InputError("image error: the mesh has no faces");
  if (uv_faces.size() != mesh.faces.size())
    throw InputError("image error: " + std::to_string(uv_faces.size()) + " uv faces for " +
                     std::to_string(mesh.faces.size()) + " faces");
  for (const Face& f : uv_faces)
    for (int k : f)
      if (k < 0 || k >= static_cast<int>(uv.size()))
        throw InputError("image error: uv index " + std::to_string(k) + " out of range");
  if (options.views < 1 || options.image_size < 1 || options.surface_samples < 0)
    throw ConfigError("image error: views and image_size must be positive");
  for (int size : options.sizes)
    if (size < 1) throw ConfigError("image error: texture sizes must be positive");

  const CheckerSignal checker(bounding_box(mesh), options.periods);
  const SurfaceSignal signal = [&](const Vec3& p) { return checker(p); };
  const UvFrame square = UvFrame::bounding_square(uv);
  const bool normalized = options.normalize == TexelBudget::TexelDensity;
  // Normalized, one texture per size serves every figure; else the rendered figures look up the
  // unit square and PEERS.md's the bounding square, one texture when the two are the same.
  const bool same_frame =
      normalized || (square.origin.isZero(1e-12) && std::abs(square.side - 1.0) < 1e-12);
  const size_t count = options.sizes.size();
  std::vector<BakeOptions> bakes(count);
  const double chart_area = normalized ? chart_uv_area(uv, uv_faces) : 0.0;
  if (normalized && !(chart_area > 0.0))
    throw InputError("image error: equal texel density needs charts of positive UV area");
  for (size_t i = 0; i < count; ++i) {
    bakes[i].size = options.sizes[i];
    bakes[i].padding_passes = options.padding_passes;
    if (normalized) std::tie(bakes[i].frame, bakes[i].size) = texel_density_frame(uv, chart_area, options.sizes[i]);
  }
  std::vector<Texture> rendered(count), peers(count);
  tbb::parallel_for(size_t{0}, count, [&](size_t i) {
    rendered[i] = bake_texture(mesh, uv, uv_faces, signal, bakes[i]);
    if (!same_frame) {
      BakeOptions bake = bakes[i];
      bake.frame = square;
      peers[i] = bake_texture(mesh, uv, uv_faces, signal, bake);
    }
  });
  const std::vector<Texture>& peer_textures = same_frame ? rendered : peers;

  const std::vector<SurfaceSample> samples = sample_surface(mesh, options.surface_samples, options.seed);
  std::vector<Vec3> sample_points(samples.size());
  for (size_t s = 0; s < samples.size(); ++s)
    sample_points[s] = point_on(mesh, samples[s].face, samples[s].barycentric);
  const std::vector<Vec3> directions = view_directions(options.views);
  const int views = static_cast<int>(directions.size());
  std::vector<std::vector<double>> view_error(views, std::vector<double>(count, 0.0));
  std::vector<long> view_pixels(views, 0);
  std::vector<std::vector<std::uint8_t>> sample_visible(views);
  std::atomic<int> done{0};
  tbb::parallel_for(0, views, [&](int n) {
    const ViewBuffer view =
        render_view(mesh, OrthographicCamera::looking_at(mesh, directions[n], options.image_size));
    for (size_t i = 0; i < view.face.size(); ++i) {
      if (view.face[i] < 0) continue;
      ++view_pixels[n];
      const Vec3 exact = checker(point_on(mesh, view.face[i], view.barycentric[i]));
      const Vec2 t = uv_on(uv, uv_faces, view.face[i], view.barycentric[i]);
      for (size_t s = 0; s < count; ++s) view_error[n][s] += squared_distance(exact, rendered[s].bilinear(t));
    }
    // A sample is visible if its pixel shows its own face or a point at its depth (within two
    // pixels, which absorbs the depth change across a pixel on steep faces).
    std::vector<std::uint8_t>& visible = sample_visible[n];
    visible.assign(samples.size(), 0);
    const int size = view.camera.size;
    const double tolerance = 2.0 * view.camera.pixel_size();
    for (size_t s = 0; s < samples.size(); ++s) {
      const Vec3 q = view.camera.project(sample_points[s]);
      const int x = std::clamp(static_cast<int>(std::floor(q.x())), 0, size - 1);
      const int y = std::clamp(static_cast<int>(std::floor(q.y())), 0, size - 1);
      const size_t i = static_cast<size_t>(y) * size + x;
      visible[s] = view.face[i] == samples[s].face || q.z() >= view.depth[i] - tolerance;
    }
    progress.report("image error", static_cast<double>(++done) / (views + 1));
  });

  // Samples in fixed chunks, summed in chunk order: the same sums for any thread count.
  constexpr size_t kChunk = 4096;
  const size_t chunks = (samples.size() + kChunk - 1) / kChunk;
  struct Sums {
    std::vector<double> weighted, plain;
    double visibility = 0.0;
  };
  std::vector<Sums> chunk_sums(chunks,
                               Sums{std::vector<double>(count, 0.0), std::vector<double>(count, 0.0)});
  tbb::parallel_for(size_t{0}, chunks, [&](size_t c) {
    Sums& sums = chunk_sums[c];
    for (size_t s = c * kChunk; s < std::min(samples.size(), (c + 1) * kChunk); ++s) {
      int seen = 0;
      for (int n = 0; n < views; ++n) seen += sample_visible[n][s];
      const double v = static_cast<double>(seen) / views;
      sums.visibility += v;
      const Vec3 exact = checker(sample_points[s]);
      const Vec2 t = uv_on(uv, uv_faces, samples[s].face, samples[s].barycentric);
      for (size_t i = 0; i < count; ++i) {
        sums.weighted[i] += v * squared_distance(exact, rendered[i].bilinear(t));
        sums.plain[i] += squared_distance(exact, peer_textures[i].bilinear(t));
      }
    }
  });

  ImageErrorReport report;
  report.views = views;
  report.image_size = options.image_size;
  report.surface_samples = static_cast<int>(samples.size());
  report.normalize = options.normalize;
  double visibility = 0.0;
  std::vector<double> weighted(count, 0.0), plain(count, 0.0);
  for (const Sums& sums : chunk_sums) {
    visibility += sums.visibility;
    for (size_t i = 0; i < count; ++i) weighted[i] += sums.weighted[i], plain[i] += sums.plain[i];
  }
  long pixels = 0;
  for (long p : view_pixels) pixels += p;
  report.mean_visibility = samples.empty() ? 0.0 : visibility / samples.size();
  for (size_t i = 0; i < count; ++i) {
    ImageErrorAtSize at;
    at.size = options.sizes[i];
    at.texture_size = bakes[i].size;
    double sum = 0.0;
    for (int n = 0; n < views; ++n) sum += view_error[n][i];
    at.rendered_sum = std::sqrt(sum);
    at.rendered_rms = pixels > 0 ? std::sqrt(sum / pixels) : 0.0;
    at.visibility_weighted = visibility > 0.0 ? std::sqrt(weighted[i] / visibility) : 0.0;
    at.surface_rms = samples.empty() ? 0.0 : std::sqrt(plain[i] / samples.size());
    report.sizes.push_back(at);
  }
  progress.report("image error", 1.0);
  return report;
}

}  // namespace fa
