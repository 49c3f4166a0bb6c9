#include "apps/pipeline/chart_budget.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <utility>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include "core/errors.hpp"
#include "core/options.hpp"
#include "metrics/atlas_stats.hpp"
#include "metrics/stretch_metric.hpp"
#include "metrics/register.hpp"
#include "segmenters/chart_filler.hpp"
#include "segmenters/chart_split.hpp"

namespace fa {
namespace {

constexpr const char* kBudgetKeys[] = {"max_stretch", "max_charts", "stretch_metric", "stretch_statistic",
                                       "min_split_faces", "split_axes", "merge_shape_weight"};

double input_area(const Chart& chart) {
  double area = 0.0;
  for (int f = 0; f < chart.mesh.num_faces(); ++f)
    if (!chart.is_filler(f)) area += face_area(chart.mesh, f);
  return area;
}

// The chart's UV area (input faces) over the area of its UV convex hull: 1 for a convex chart,
// small for a snake or a crescent, which waste the packer's rectangles around them.
double hull_fill(const ChartUV& chart) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_2> points, hull;
  points.reserve(chart.uv.size());
  for (const Vec2& p : chart.uv) points.emplace_back(p.x(), p.y());
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  const double hull_area = hull.size() < 3 ? 0.0 : CGAL::polygon_area_2(hull.begin(), hull.end(), Kernel());
  double area = 0.0;
  for (int f = 0; f < chart.chart.mesh.num_faces(); ++f) {
    if (chart.chart.is_filler(f)) continue;
    const Face& face = chart.chart.mesh.faces[f];
    area += std::abs(signed_area({chart.uv[face[0]], chart.uv[face[1]], chart.uv[face[2]]}));
  }
  return hull_area > 0.0 ? std::min(1.0, area / hull_area) : 0.0;
}

// The area-weighted mean stretch of unfolded pieces.
double mean_stretch(std::span<const UnfoldedChart> pieces) {
  double weighted = 0.0, area = 0.0;
  for (const UnfoldedChart& piece : pieces) {
    const double a = input_area(piece.uv.chart);
    weighted += a * piece.stretch;
    area += a;
  }
  return area > 0.0 ? weighted / area : 0.0;
}

bool any_own_budget(const std::vector<UnfoldedChart>& charts) {
  return std::any_of(charts.begin(), charts.end(), [](const UnfoldedChart& c) { return c.max_stretch > 0.0; });
}

// Splits every chart above the distortion budget until none is left to split; returns the number
// of rounds, charts split and charts left above it because no split was possible.
nlohmann::json split_over_budget(std::vector<UnfoldedChart>& charts, const ChartBudgetOptions& options,
                                 const UnfoldBatch& unfold, int& next_number) {
  int rounds = 0, split = 0;
  std::vector<char> settled(charts.size(), 0);  // cannot be split (too small, or no cut found)
  for (;;) {
    // Per chart, the splits tried (one per axis that cuts it), all unfolded in one batch.
    std::vector<std::vector<std::vector<Chart>>> tries(charts.size());
    std::vector<UnfoldRequest> requests;
    for (size_t c = 0; c < charts.size(); ++c) {
      const double budget = chart_max_stretch(charts[c], options);
      if (settled[c] || !(budget > 0.0) || charts[c].stretch <= budget) continue;
      if (charts[c].uv.chart.num_input_faces() < options.min_split_faces) {
        settled[c] = 1;
        continue;
      }
      for (int axis = 0; axis < options.split_axes; ++axis) {
        std::vector<Chart> pieces = split_chart(charts[c].uv.chart, {.axis = axis, .seams = options.seams});
        if (pieces.size() >= 2) tries[c].push_back(std::move(pieces));
      }
      if (tries[c].empty()) settled[c] = 1;
      for (const std::vector<Chart>& pieces : tries[c])
        for (const Chart& piece : pieces) requests.push_back({&piece, next_number++, charts[c].component});
    }
    if (requests.empty()) break;
    ++rounds;
    std::vector<UnfoldedChart> unfolded = unfold(requests);
    for (UnfoldedChart& piece : unfolded)
      if (piece.failure.empty()) piece.stretch = chart_stretch(piece.uv, options);
    std::vector<UnfoldedChart> next;
    std::vector<char> next_settled;
    size_t r = 0;
    for (size_t c = 0; c < charts.size(); ++c) {
      // The try whose pieces stretch least; one with a piece the parameterizer gave up on is out.
      std::span<UnfoldedChart> best;
      for (const std::vector<Chart>& pieces : tries[c]) {
        const std::span<UnfoldedChart> these(unfolded.data() + r, pieces.size());
        r += pieces.size();
        if (std::any_of(these.begin(), these.end(), [](const UnfoldedChart& u) { return !u.failure.empty(); }))
          continue;
        if (best.empty() || mean_stretch(these) < mean_stretch(best)) best = these;
      }
      if (best.empty()) {
        next.push_back(std::move(charts[c]));
        next_settled.push_back(tries[c].empty() ? settled[c] : 1);
        continue;
      }
      ++split;
      for (UnfoldedChart& piece : best) {
        piece.origin = "split";
        piece.max_stretch = charts[c].max_stretch;
        next.push_back(std::move(piece));
        next_settled.push_back(0);
      }
    }
    charts = std::move(next);
    settled = std::move(next_settled);
  }
  int above = 0;
  for (const UnfoldedChart& chart : charts) {
    const double budget = chart_max_stretch(chart, options);
    above += budget > 0.0 && chart.stretch > budget ? 1 : 0;
  }
  return {{"split_rounds", rounds}, {"charts_split", split}, {"charts_above_max_stretch", above}};
}

// The union of two neighbouring charts, unfolded, and what taking it costs.
struct MergeCandidate {
  std::optional<UnfoldedChart> merged;  //!< nothing when the union is not a disk or did not unfold
  //! Stretch of the union minus the pair's area-weighted mean, plus merge_shape_weight times the
  //! hull fill the union loses against the pair's area-weighted mean.
  double increase = 0.0;
};

// Merges neighbouring charts, cheapest first, down to options.max_charts; returns the number of
// merges and of unions unfolded to price them.
nlohmann::json merge_to_chart_budget(std::vector<UnfoldedChart>& charts, const ChartBudgetOptions& options,
                                     const UnfoldBatch& unfold, int& next_number) {
  int merges = 0, unions = 0;
  std::map<int, std::vector<std::uint64_t>> edge_keys;                 // by chart number
  std::map<std::pair<int, int>, MergeCandidate> candidates;           // by chart numbers
  auto keys_of = [&](const UnfoldedChart& chart) -> const std::vector<std::uint64_t>& {
    auto it = edge_keys.find(chart.number);
    if (it == edge_keys.end()) it = edge_keys.emplace(chart.number, boundary_input_edge_keys(chart.uv.chart)).first;
    return it->second;
  };
  std::map<int, double> fills;  // hull_fill by chart number
  auto fill_of = [&](const UnfoldedChart& chart) {
    auto it = fills.find(chart.number);
    if (it == fills.end()) it = fills.emplace(chart.number, hull_fill(chart.uv)).first;
    return it->second;
  };
  auto neighbours = [&](const UnfoldedChart& a, const UnfoldedChart& b) {
    if (a.component != b.component) return false;
    const std::vector<std::uint64_t>& ka = keys_of(a);
    const std::vector<std::uint64_t>& kb = keys_of(b);
    for (size_t i = 0, j = 0; i < ka.size() && j < kb.size();) {
      if (ka[i] == kb[j]) return true;
      ka[i] < kb[j] ? ++i : ++j;
    }
    return false;
  };
  while (static_cast<int>(charts.size()) > options.max_charts) {
    // Price every neighbouring pair not priced yet, all unions in one batch.
    std::vector<std::pair<int, int>> pending;
    std::vector<Chart> glued;
    for (size_t a = 0; a < charts.size(); ++a)
      for (size_t b = a + 1; b < charts.size(); ++b) {
        const std::pair<int, int> key{charts[a].number, charts[b].number};
        if (candidates.count(key) || !neighbours(charts[a], charts[b])) continue;
        std::optional<Chart> merged = glue_neighbour_charts(charts[a].uv.chart, charts[b].uv.chart);
        candidates[key];
        if (!merged) continue;
        pending.push_back(key);
        glued.push_back(std::move(*merged));
      }
    std::map<int, const UnfoldedChart*> by_number;
    for (const UnfoldedChart& chart : charts) by_number[chart.number] = &chart;
    std::vector<UnfoldRequest> requests;
    for (size_t k = 0; k < glued.size(); ++k)
      requests.push_back({&glued[k], next_number++, by_number.at(pending[k].first)->component});
    std::vector<UnfoldedChart> unfolded = requests.empty() ? std::vector<UnfoldedChart>{} : unfold(requests);
    unions += static_cast<int>(unfolded.size());
    for (size_t k = 0; k < unfolded.size(); ++k) {
      if (!unfolded[k].failure.empty()) continue;
      const UnfoldedChart& a = *by_number.at(pending[k].first);
      const UnfoldedChart& b = *by_number.at(pending[k].second);
      MergeCandidate& candidate = candidates[pending[k]];
      candidate.merged = std::move(unfolded[k]);
      candidate.merged->origin = "merged";
      candidate.merged->max_stretch = a.max_stretch;  // neighbours are of one component: the same budget
      candidate.merged->stretch = chart_stretch(candidate.merged->uv, options);
      const double area_a = input_area(a.uv.chart), area_b = input_area(b.uv.chart);
      const double before = area_a + area_b > 0.0 ? (area_a * a.stretch + area_b * b.stretch) / (area_a + area_b) : 0.0;
      candidate.increase = candidate.merged->stretch - before;
      if (options.merge_shape_weight > 0.0) {
        const double fill_before = area_a + area_b > 0.0
                                       ? (area_a * fill_of(a) + area_b * fill_of(b)) / (area_a + area_b)
                                       : 0.0;
        candidate.increase += options.merge_shape_weight * (fill_before - hull_fill(candidate.merged->uv));
      }
    }

    // The cheapest admissible pair; the first in list order among equals.
    size_t best_a = 0, best_b = 0;
    MergeCandidate* best = nullptr;
    for (size_t a = 0; a < charts.size(); ++a)
      for (size_t b = a + 1; b < charts.size(); ++b) {
        const auto it = candidates.find({charts[a].number, charts[b].number});
        if (it == candidates.end() || !it->second.merged) continue;
        const double budget = chart_max_stretch(*it->second.merged, options);
        if (budget > 0.0 && it->second.merged->stretch > budget) continue;
        if (best && it->second.increase >= best->increase) continue;
        best = &it->second, best_a = a, best_b = b;
      }
    if (!best) break;
    const int gone_a = charts[best_a].number, gone_b = charts[best_b].number;
    charts[best_a] = std::move(*best->merged);
    charts.erase(charts.begin() + static_cast<std::ptrdiff_t>(best_b));
    ++merges;
    // The pairs of the two charts that went are never priced again: their unions go.
    std::erase_if(candidates, [&](const auto& entry) {
      const auto& [a, b] = entry.first;
      return a == gone_a || b == gone_a || a == gone_b || b == gone_b;
    });
    edge_keys.erase(gone_a);
    edge_keys.erase(gone_b);
    fills.erase(gone_a);
    fills.erase(gone_b);
  }
  return {{"merges", merges}, {"unions_unfolded", unions}};
}

}  // namespace

nlohmann::json ChartBudgetOptions::to_json() const {
  return {{"max_stretch", max_stretch},
          {"max_charts", max_charts},
          {"stretch_metric", metric},
          {"stretch_statistic", statistic == StretchStatistic::Mean ? "mean" : "p95"},
          {"min_split_faces", min_split_faces},
          {"split_axes", split_axes},
          {"merge_shape_weight", merge_shape_weight}};
}

SegmenterSection read_segmenter_section(const YAML::Node& section) {
  SegmenterSection result;
  if (!section || !section.IsMap()) {
    // A section the document cannot have (the configuration is not a map) stays null, which the
    // registry reports; assigning such a node would throw yaml-cpp's InvalidNode instead.
    if (section.IsDefined()) result.segmenter = section;
    return result;
  }
  result.segmenter = YAML::Clone(section);
  for (const char* key : kBudgetKeys) result.segmenter.remove(key);
  ChartBudgetOptions& budget = result.budget;
  YAML::Node keys(YAML::NodeType::Map);
  for (const char* key : kBudgetKeys)
    if (section[key]) keys[key] = section[key];
  OptionReader reader(keys, "segmenter");
  reader.read("max_stretch", budget.max_stretch);
  reader.read("max_charts", budget.max_charts);
  reader.read("stretch_metric", budget.metric);
  reader.read_choice("stretch_statistic", budget.statistic,
                     {{"mean", StretchStatistic::Mean}, {"p95", StretchStatistic::P95}});
  reader.read("min_split_faces", budget.min_split_faces);
  reader.read("split_axes", budget.split_axes);
  reader.read("merge_shape_weight", budget.merge_shape_weight);
  reader.finish();
  OptionReader whole(section, "segmenter");
  budget.seams = SeamStraighteningOptions::read(whole);
  if (!(budget.max_stretch >= 0.0) || !std::isfinite(budget.max_stretch))
    throw ConfigError("segmenter.max_stretch must be a number >= 0 (0: no distortion budget); got " +
                      std::to_string(budget.max_stretch));
  if (budget.max_charts < 0)
    throw ConfigError("segmenter.max_charts must be >= 0 (0: no chart budget); got " +
                      std::to_string(budget.max_charts));
  if (budget.min_split_faces < 1)
    throw ConfigError("segmenter.min_split_faces must be >= 1; got " + std::to_string(budget.min_split_faces));
  if (budget.split_axes < 1 || budget.split_axes > 3)
    throw ConfigError("segmenter.split_axes must be 1, 2 or 3; got " + std::to_string(budget.split_axes));
  if (!(budget.merge_shape_weight >= 0.0) || !std::isfinite(budget.merge_shape_weight))
    throw ConfigError("segmenter.merge_shape_weight must be a number >= 0; got " +
                      std::to_string(budget.merge_shape_weight));
  register_metrics();
  if (!StretchMetricRegistry::instance().contains(budget.metric))
    throw ConfigError("segmenter.stretch_metric: unknown stretch metric '" + budget.metric + "'");
  return result;
}

double chart_stretch(const ChartUV& chart, const ChartBudgetOptions& options) {
  StretchStatsOptions stats_options;
  stats_options.metrics = {options.metric};
  const AtlasStretchStats stats = measure_stretch(chart, stats_options);
  if (stats.metrics.empty()) return 0.0;
  return options.statistic == StretchStatistic::Mean ? stats.metrics.front().mean : stats.metrics.front().p95;
}

double chart_max_stretch(const UnfoldedChart& chart, const ChartBudgetOptions& options) {
  if (chart.max_stretch > 0.0 && options.max_stretch > 0.0) return std::min(chart.max_stretch, options.max_stretch);
  return std::max(chart.max_stretch, options.max_stretch);
}

bool chart_budget_applies(const std::vector<UnfoldedChart>& charts, const ChartBudgetOptions& options) {
  return options.active() || any_own_budget(charts);
}

nlohmann::json apply_chart_budget(std::vector<UnfoldedChart>& charts, const ChartBudgetOptions& options,
                                  const UnfoldBatch& unfold, int& next_number) {
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json report = options.to_json();
  report["charts_before"] = charts.size();
  if (options.max_stretch > 0.0 || any_own_budget(charts)) report.update(split_over_budget(charts, options, unfold, next_number));
  if (options.max_charts > 0) report.update(merge_to_chart_budget(charts, options, unfold, next_number));
  report["charts_after"] = charts.size();
  report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace fa
