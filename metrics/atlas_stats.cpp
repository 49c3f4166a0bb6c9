#include "metrics/atlas_stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>

#include <tbb/parallel_for.h>

#include "metrics/green_lagrange.hpp"
#include "metrics/register.hpp"

namespace fa {
namespace {

// The first figure, in ascending (figure, weight) order, at which the running weight reaches
// `fraction` of the total. Found by halving the range with nth_element rather than by sorting it
// (a 1.7M-triangle atlas: 1.7M pairs per metric): the pairs left of the range are all smaller
// than those in it, and only their weight is kept.
double weighted_percentile(std::vector<std::pair<double, double>> figure_weight, double fraction) {
  if (figure_weight.empty()) return 0.0;
  double total = 0.0;
  for (const auto& [figure, weight] : figure_weight) total += weight;
  const double target = fraction * total;
  auto first = figure_weight.begin(), last = figure_weight.end();
  double before = 0.0;  // weight of the pairs left of [first, last)
  while (last - first > 64) {
    const auto middle = first + (last - first) / 2;
    std::nth_element(first, middle, last);
    double left = 0.0;
    for (auto it = first; it != middle; ++it) left += it->second;
    if (before + left >= target) {
      last = middle;
    } else {
      before += left;
      first = middle;
    }
  }
  std::sort(first, last);
  for (auto it = first; it != last; ++it) {
    before += it->second;
    if (before >= target) return it->first;
  }
  return (last - 1)->first;
}

// The input (non-filler) triangles of `chart`, numbered `number`.
void add_chart_samples(const ChartUV& chart, int number, std::vector<StretchSample>& samples) {
  const Mesh& mesh = chart.chart.mesh;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (chart.chart.is_filler(f)) continue;
    const Face& t = mesh.faces[f];
    samples.push_back({flatten_triangle(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]),
                       {chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]},
                       number});
  }
}

// One metric's area-weighted figures over the (jacobian, area) pairs of an atlas.
MetricStats metric_stats(const std::string& name, const StretchMetric& metric,
                         const std::vector<std::pair<Matrix2, double>>& jacobian_area, double total_area) {
  MetricStats m;
  m.metric = name;
  double sum_figure = 0.0, sum_square = 0.0, sum_density = 0.0;
  std::vector<std::pair<double, double>> figure_weight;
  figure_weight.reserve(jacobian_area.size());
  for (const auto& [j, area] : jacobian_area) {
    const double density = metric.density(j, nullptr);
    const double figure = metric.figure(density);
    sum_density += area * density;
    sum_figure += area * figure;
    sum_square += area * figure * figure;
    m.max = std::max(m.max, figure);
    figure_weight.emplace_back(figure, area);
  }
  m.mean = sum_figure / total_area;
  m.rms = std::sqrt(sum_square / total_area);
  m.norm = metric.figure(sum_density / total_area);
  m.p95 = weighted_percentile(std::move(figure_weight), 0.95);
  return m;
}

}  // namespace

nlohmann::json AtlasStretchStats::to_json() const {
  nlohmann::json json = {{"triangles", triangles},
                         {"rho", rho},
                         {"flipped", flipped},
                         {"degenerate", degenerate},
                         {"gl_mean_E", gl_mean_e},
                         {"gl_conformal_mean", gl_conformal_mean},
                         {"gl_area_mean", gl_area_mean},
                         {"sander_L2", sander_l2}};
  nlohmann::json per_metric = nlohmann::json::object();
  for (const MetricStats& m : metrics)
    per_metric[m.metric] = {{"mean", m.mean}, {"rms", m.rms}, {"norm", m.norm}, {"max", m.max}, {"p95", m.p95}};
  json["metrics"] = per_metric;
  return json;
}

AtlasStretchStats measure_stretch(const std::vector<StretchSample>& samples, const StretchStatsOptions& options) {
  register_metrics();
  AtlasStretchStats stats;
  stats.triangles = static_cast<int>(samples.size());
  double area_3d = 0.0, area_uv = 0.0;
  std::map<int, long> orientation_balance;  // per chart: #positive − #negative
  for (const StretchSample& s : samples) {
    const double a = signed_area(s.uv);
    area_3d += s.surface.area;
    area_uv += std::abs(a);
    orientation_balance[s.chart] += (a > 0.0) - (a < 0.0);
  }
  stats.rho = area_uv > 0.0 ? std::sqrt(area_3d / area_uv) : 1.0;

  // The ρ-scaled triangles that take part in the figures.
  std::vector<std::pair<Matrix2, double>> jacobian_area;
  for (const StretchSample& s : samples) {
    const double a = signed_area(s.uv);
    const bool majority_positive = orientation_balance[s.chart] >= 0;
    if (a != 0.0 && (a > 0.0) != majority_positive) ++stats.flipped;
    if (stats.rho * stats.rho * std::abs(a) <= options.degenerate_area_ratio * s.surface.area) {
      ++stats.degenerate;
      continue;
    }
    if (!(s.surface.area > 0.0)) continue;
    UVTriangle scaled = s.uv;
    for (Vec2& p : scaled) p *= stats.rho;
    jacobian_area.emplace_back(surface_jacobian(s.surface, scaled), s.surface.area);
  }
  double total_area = 0.0;
  for (const auto& [j, area] : jacobian_area) total_area += area;
  if (total_area <= 0.0) return stats;

  double conformal = 0.0, area_part = 0.0;
  for (const auto& [j, area] : jacobian_area) {
    conformal += area * std::sqrt(GreenLagrangeMetric::conformal_part(j));
    area_part += area * std::sqrt(GreenLagrangeMetric::area_part(j));
  }
  stats.gl_conformal_mean = conformal / total_area;
  stats.gl_area_mean = area_part / total_area;

  std::vector<std::unique_ptr<StretchMetric>> metrics;
  for (const std::string& name : options.metrics)
    metrics.push_back(StretchMetricRegistry::instance().create(YAML::Node(name), "stretch metric"));
  // The metrics are independent, one task each: a 1.7M-triangle atlas sorts 1.7M figures per metric.
  stats.metrics.resize(metrics.size());
  tbb::parallel_for(size_t{0}, metrics.size(), [&](size_t k) {
    stats.metrics[k] = metric_stats(options.metrics[k], *metrics[k], jacobian_area, total_area);
  });
  for (const MetricStats& m : stats.metrics) {
    if (m.metric == "green-lagrange") stats.gl_mean_e = m.mean;
    if (m.metric == "sander-l2") stats.sander_l2 = m.norm;
  }
  return stats;
}

AtlasStretchStats measure_stretch(const std::vector<ChartUV>& charts, const StretchStatsOptions& options) {
  std::vector<StretchSample> samples;
  for (size_t c = 0; c < charts.size(); ++c) add_chart_samples(charts[c], static_cast<int>(c), samples);
  return measure_stretch(samples, options);
}

AtlasStretchStats measure_stretch(const ChartUV& chart, const StretchStatsOptions& options) {
  std::vector<StretchSample> samples;
  add_chart_samples(chart, 0, samples);
  return measure_stretch(samples, options);
}

AtlasStretchStats measure_stretch(const Mesh& mesh, const std::vector<Vec2>& uv, const std::vector<Face>& uv_faces,
                                  const std::vector<int>& face_chart, const StretchStatsOptions& options) {
  std::vector<StretchSample> samples;
  samples.reserve(mesh.faces.size());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Face& t = mesh.faces[f];
    const Face& w = uv_faces[f];
    samples.push_back({flatten_triangle(mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]),
                       {uv[w[0]], uv[w[1]], uv[w[2]]},
                       face_chart[f]});
  }
  return measure_stretch(samples, options);
}

}  // namespace fa
