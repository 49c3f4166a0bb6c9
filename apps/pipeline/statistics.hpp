#pragma once
// The statistics of the compare layout (compare_table.hpp): medians and their spread over the
// runs of one mesh, and the Wilcoxon signed-rank test of paired differences across meshes.

#include <cstdint>
#include <vector>

namespace fa {

//! The middle value (the mean of the two middle ones for an even count). \pre !values.empty().
double median(std::vector<double> values);

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

//! The percentile bootstrap 95 % interval of the median: `resamples` resamples with replacement,
//! drawn from a SplitMix64 stream started at `seed` (so the bytes are the same on every
//! platform), the 2.5 % and 97.5 % order statistics of their medians. \pre !values.empty().
Interval bootstrap_median_interval(const std::vector<double>& values, int resamples = 2000, std::uint64_t seed = 1);

//! The Wilcoxon signed-rank test of H0 "the differences are symmetric about 0", two-sided.
//! Zero differences are dropped (Wilcoxon's own rule) and counted; tied |d| share the mean of
//! their ranks. Up to kWilcoxonExactLimit non-zero differences the p-value is exact: the
//! probability, over the 2^n equally likely sign patterns of the observed ranks (ties included),
//! of a W+ at least as far from n(n+1)/4 as the observed one, counted by dynamic programming over
//! doubled ranks. Beyond it, the normal approximation: mean n(n+1)/4, variance n(n+1)(2n+1)/24
//! less Σ (t³ - t)/48 over groups of t tied ranks, with a continuity correction of 1/2.
struct WilcoxonResult {
  int n = 0;             //!< non-zero differences
  int zeros = 0;         //!< differences equal to 0, left out
  double w_plus = 0.0;   //!< sum of the ranks of the positive differences
  double w_minus = 0.0;  //!< sum of the ranks of the negative differences
  double p_value = 1.0;  //!< 1 when n == 0
  bool exact = true;
};

inline constexpr int kWilcoxonExactLimit = 25;

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences);

}  // namespace fa
