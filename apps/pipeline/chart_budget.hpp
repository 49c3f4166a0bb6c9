#pragma once
// The distortion budget and the chart budget (issue 18): what a user trades between stretch and
// seams. The paper fixes the number of charts by the shape's features; PartUV-style tools let the
// user fix a stretch threshold per chart instead, and take the fewest charts that meet it.
//  - Distortion budget (`segmenter.max_stretch` T): after every chart is unfolded, each chart whose
//    stretch exceeds T is cut in two by the paper's flat-ellipsoid split along its longest axis
//    (segmenters/chart_split.hpp; the cuts across its two longest axes are both tried, and the one
//    whose pieces stretch least is kept), the pieces are unfolded again, and so on until every
//    chart meets T or has fewer input faces than `min_split_faces`.
//  - Chart budget (`segmenter.max_charts` N): while there are more than N charts, the two
//    neighbouring charts of one component whose union (still a disk with its filler, see
//    glue_neighbour_charts) raises the stretch least, and loses least convexity (weighted by
//    `merge_shape_weight`), are replaced by that union, unfolded; a union above T, when T is
//    given, is never taken.
//  - A segmenter may ask for a distortion budget of its own for a component's charts
//    (Segmentation::max_stretch: the feature segmenter does for man-made components); it works as
//    T for those charts, the smaller of the two holding where both are set.
// Both sit between unfolding and packing, so they work with any segmenter and parameterizer; the
// segmenter knows nothing of them. Off (the defaults), the pipeline is the paper's, byte for byte.
// Cost: every split unfolds its pieces once; the chart budget unfolds the union of every
// neighbouring pair once, and of the merged chart's new pairs after each merge.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/chart.hpp"
#include "segmenters/seam_straightening.hpp"

namespace fa {

enum class StretchStatistic { Mean, P95 };

struct ChartBudgetOptions {
  double max_stretch = 0.0;  //!< T; 0: no distortion budget (the paper). Not in the paper.
  int max_charts = 0;        //!< N; 0: no chart budget (the paper). Not in the paper.
  //! The registered StretchMetric whose per-chart figure is held against T (default
  //! green-lagrange: E_t of eq. 19, as the report's gl_mean_E), measured with the chart's own ρ.
  std::string metric = "green-lagrange";
  //! Area-weighted mean over the chart's input triangles (default), or its 95th percentile.
  StretchStatistic statistic = StretchStatistic::Mean;
  //! Charts with fewer input faces are not split, whatever their stretch (default 100).
  int min_split_faces = 100;
  //! Splits tried per chart: across its 1, 2 or 3 principal axes of largest extent; the one whose
  //! pieces have the lowest area-weighted stretch is kept (default 2: each try costs an unfolding
  //! of the pieces, and the third axis of a chart is its thickness).
  int split_axes = 2;
  //! The chart budget's price of a merge adds this weight times the convex-hull fill (UV area over
  //! UV hull area) the union loses against the pair (default 1). 0 prices stretch alone, which
  //! chains pieces into snakes: bunny at T = 0.3, N = 6 packs at 0.50 instead of 0.59 and its image
  //! RMS at 128 is 15 % higher (bench/RESULTS.md, "Budgets").
  double merge_shape_weight = 1.0;
  //! The `seams` map of the segmenter section (read here as well as by the feature segmenter):
  //! whether the border between the pieces of a split is straightened (default off).
  SeamStraighteningOptions seams;

  bool active() const { return max_stretch > 0.0 || max_charts > 0; }
  nlohmann::json to_json() const;
};

//! A `segmenter` section without the budget keys, for the segmenter's registry, and the budget.
struct SegmenterSection {
  YAML::Node segmenter;
  ChartBudgetOptions budget;
};

//! Takes the budget keys out of a `segmenter` section (a name or a map): max_stretch (>= 0),
//! max_charts (>= 0), stretch_metric, stretch_statistic (mean | p95), min_split_faces (>= 1),
//! split_axes (1 .. 3), merge_shape_weight (>= 0); and the `seams` map, which stays in the section
//! for the segmenter too.
//! The section itself is left as it is. \throw ConfigError naming `segmenter.<key>` for a bad value.
SegmenterSection read_segmenter_section(const YAML::Node& section);

//! A chart to unfold: `number` picks its seed (the segmenter's charts are 0 .. n-1, the budget's
//! pieces and unions get the next numbers in the order they are made), `component` names it.
struct UnfoldRequest {
  const Chart* chart = nullptr;
  int number = 0;
  int component = 0;
};

//! A chart with its map, as the pipeline carries it from unfolding to packing.
struct UnfoldedChart {
  ChartUV uv;
  int number = 0;
  int component = 0;
  double seconds = 0.0;     //!< its unfolding's wall time
  std::string failure;      //!< the parameterizer's error; empty when it succeeded
  std::string origin = "segmenter";  //!< "segmenter", "split" (a piece) or "merged" (a union)
  double stretch = 0.0;     //!< chart_stretch() under the budget's metric and statistic
  //! The segmenter's distortion budget for this chart (Segmentation::max_stretch; pieces of a split
  //! keep it); 0: only `max_stretch` of the options.
  double max_stretch = 0.0;
};

//! Unfolds the requested charts (results in request order, whatever the number of threads).
using UnfoldBatch = std::function<std::vector<UnfoldedChart>(const std::vector<UnfoldRequest>&)>;

//! The stretch of one unfolded chart by `options.metric` and `options.statistic` over its input
//! triangles, with its own ρ (eq. 16); 0 for a chart without measurable triangles.
double chart_stretch(const ChartUV& chart, const ChartBudgetOptions& options);

//! The distortion budget that holds for `chart`: the smaller of its own and the options' where
//! both are set, else whichever is (0: none).
double chart_max_stretch(const UnfoldedChart& chart, const ChartBudgetOptions& options);

//! Whether apply_chart_budget has anything to do for `charts`: a budget in `options`, or a chart
//! with its own distortion budget.
bool chart_budget_applies(const std::vector<UnfoldedChart>& charts, const ChartBudgetOptions& options);

//! Applies the budgets of `options` to `charts` (every chart unfolded without failure, stretch
//! filled in): splits, then merges, as the file comment says. Pieces take their parent's place in
//! the list and a union its first chart's. `next_number` is the number of the next chart made.
//! \post every input face is in exactly one chart, every chart is a disk with its filler.
//! Returns what was done, for the report.
nlohmann::json apply_chart_budget(std::vector<UnfoldedChart>& charts, const ChartBudgetOptions& options,
                                  const UnfoldBatch& unfold, int& next_number);

}  // namespace fa
