#include "segmenters/separating_region.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace fa {
namespace {

// Area of { f <= t } inside a triangle of area `area` whose corner values are sorted a <= b <= c:
// the sub-level set is a similar triangle (quadratic in t) below b and the complement of one above.
double area_below(double t, double a, double b, double c, double area) {
  if (t <= a) return 0.0;
  if (t >= c) return area;
  if (t <= b) return area * (t - a) * (t - a) / ((b - a) * (c - a));
  return area - area * (c - t) * (c - t) / ((c - a) * (c - b));
}

}  // namespace

std::vector<double> band_areas(const Mesh& mesh, const std::vector<double>& f, int bands) {
  std::vector<double> areas(std::max(bands, 1), 0.0);
  for (int face = 0; face < mesh.num_faces(); ++face) {
    const double area = face_area(mesh, face);
    if (!(area > 0.0)) continue;
    std::array<double, 3> values;
    for (int k = 0; k < 3; ++k) values[k] = std::clamp(f[mesh.faces[face][k]], 0.0, 1.0);
    std::sort(values.begin(), values.end());
    const auto [a, b, c] = values;
    const int first = std::min(bands - 1, static_cast<int>(std::floor(a * bands)));
    const int last = std::min(bands - 1, static_cast<int>(std::floor(c * bands)));
    if (first == last || c - a <= 0.0) {
      areas[first] += area;
      continue;
    }
    double below_previous = 0.0;
    for (int i = first; i <= last; ++i) {
      const double below = i == last ? area : area_below(static_cast<double>(i + 1) / bands, a, b, c, area);
      areas[i] += below - below_previous;
      below_previous = below;
    }
  }
  return areas;
}

std::vector<double> gaussian_smooth(std::vector<double> values, int passes) {
  const int n = static_cast<int>(values.size());
  if (n < 2) return values;
  std::vector<double> next(n);
  for (int pass = 0; pass < passes; ++pass) {
    for (int i = 0; i < n; ++i) {
      const double left = i > 0 ? values[i - 1] : -values[0];
      const double right = i + 1 < n ? values[i + 1] : -values[n - 1];
      next[i] = 0.25 * left + 0.5 * values[i] + 0.25 * right;
    }
    values.swap(next);
  }
  return values;
}

std::vector<double> second_derivative(const std::vector<double>& values) {
  const int n = static_cast<int>(values.size());
  std::vector<double> result(n, 0.0);
  for (int i = 1; i + 1 < n; ++i) result[i] = values[i - 1] - 2.0 * values[i] + values[i + 1];
  return result;
}

SeparatingLevel find_separating_level(const Mesh& mesh, const std::vector<double>& f,
                                      const SeparatingRegionOptions& options, double min_level) {
  if (options.bands < 3) throw ConfigError("separating region: 'bands' must be at least 3");
  if (options.smoothing_passes < 0) throw ConfigError("separating region: 'smoothing_passes' must be >= 0");
  SeparatingLevel result;
  result.areas = band_areas(mesh, f, options.bands);
  result.smoothed = gaussian_smooth(result.areas, options.smoothing_passes);
  const std::vector<double> curvature = second_derivative(result.smoothed);
  const double largest = *std::max_element(result.smoothed.begin(), result.smoothed.end());
  if (!(largest > 0.0)) return result;
  // R must not reach the tip (m - eps > 0) and the end bands have no second difference.
  const int first = std::max(1, static_cast<int>(std::ceil(options.half_width * options.bands)));
  double best_value = -INFINITY;
  for (int i = first; i + 1 < options.bands; ++i) {
    const double value = curvature[i] / largest;
    const bool rising = result.smoothed[i + 1] > result.smoothed[i - 1];
    const bool peak = curvature[i] >= curvature[i - 1] && curvature[i] > curvature[i + 1];
    if (!rising || !peak || (i + 0.5) / options.bands - options.half_width <= min_level) continue;
    if (value < options.min_jump) {
      if (result.band < 0) result.curvature = std::max(result.curvature, value);
      continue;
    }
    if (value > best_value) {  // ties: the first one (determinism)
      best_value = value;
      result.band = i;
      if (options.first_peak) break;
    }
  }
  if (result.band < 0) return result;
  result.level = (result.band + 0.5) / options.bands;
  result.curvature = best_value;
  return result;
}

std::vector<int> separating_region_faces(const Mesh& mesh, const std::vector<double>& f, double level,
                                         double half_width) {
  std::vector<int> faces;
  for (int face = 0; face < mesh.num_faces(); ++face) {
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < 3; ++k) {
      lo = std::min(lo, f[mesh.faces[face][k]]);
      hi = std::max(hi, f[mesh.faces[face][k]]);
    }
    if (hi >= level - half_width && lo <= level + half_width) faces.push_back(face);
  }
  return faces;
}

std::vector<double> normalized_distances(const Mesh& mesh, std::vector<double> distances) {
  std::vector<char> referenced(mesh.num_vertices(), 0);
  for (const Face& face : mesh.faces)
    for (int v : face) referenced[v] = 1;
  double largest = 0.0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!referenced[v]) continue;
    if (!std::isfinite(distances[v]))
      throw TopologyError("separating region: vertex " + std::to_string(v) + " is unreachable from the tip");
    largest = std::max(largest, distances[v]);
  }
  if (!(largest > 0.0)) throw TopologyError("separating region: every distance from the tip is zero");
  for (double& d : distances) d = std::isfinite(d) ? d / largest : 1.0;
  return distances;
}

}  // namespace fa
