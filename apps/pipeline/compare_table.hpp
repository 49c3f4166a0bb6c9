#pragma once
// The compare layout of `featureatlas table`: every variant against a baseline, over seeds and
// repetitions and across meshes. Three tables:
//   1. per mesh and variant, the median over the successful runs of each figure and its spread
//      (min–max, or the bootstrap 95 % interval of the median);
//   2. per mesh, each variant's paired difference to the baseline in percent of the baseline,
//      100 (variant - baseline) / baseline run by run (same seed and repetition: with a seeded
//      segmenter, the same segmentation), the median over the pairs (bench/compare_plot.py draws it);
//   3. across meshes, per variant and figure: the median of those differences, on how many meshes
//      the variant is lower, and the Wilcoxon signed-rank test of the differences (statistics.hpp).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/pipeline/results_table.hpp"

namespace fa {

enum class Spread {
  MinMax,     //!< the smallest and largest value over the runs
  Bootstrap,  //!< the percentile bootstrap 95 % interval of the median (2000 resamples, seed 1)
};

struct CompareOptions {
  std::string baseline;          //!< the variant the others are paired with; required
  Spread spread = Spread::MinMax;
};

//! "min-max" or "bootstrap". \throw ConfigError otherwise.
Spread parse_spread(const std::string& name);

//! The three tables above, from suite results (results_file.hpp). Figures: charts, GL mean E,
//! Sander L2, packing ratio, and the image error (eq. 21 per pixel, `rendered_rms`) at 128 and
//! 256, normalized or not as the runs measured it.
//! \throw ConfigError when no run has the baseline variant (the message lists the variants).
std::vector<Table> make_compare_tables(const std::vector<nlohmann::json>& records, const CompareOptions& options);

//! The tables rendered one after the other, a blank line between.
std::string render_tables(const std::vector<Table>& tables, TableFormat format);

}  // namespace fa
