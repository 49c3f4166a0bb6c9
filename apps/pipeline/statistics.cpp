#include "apps/pipeline/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fa {
namespace {

std::uint64_t split_mix(std::uint64_t& state) {
  std::uint64_t z = state += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

//! Sign patterns of ranks r_i (given doubled, so integers) with Σ over the positive ones = s,
//! for every s: the exact null distribution of 2 W+, as counts out of 2^n.
std::vector<double> doubled_rank_sum_counts(const std::vector<int>& doubled_ranks) {
  const int total = std::accumulate(doubled_ranks.begin(), doubled_ranks.end(), 0);
  std::vector<double> counts(static_cast<size_t>(total) + 1, 0.0);
  counts[0] = 1.0;
  int reach = 0;
  for (const int r : doubled_ranks) {
    for (int s = reach; s >= 0; --s)
      if (counts[s] > 0.0) counts[s + r] += counts[s];
    reach += r;
  }
  return counts;
}

double normal_upper_tail(double z) {
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

}  // namespace

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Interval bootstrap_median_interval(const std::vector<double>& values, int resamples, std::uint64_t seed) {
  std::uint64_t state = seed;
  std::vector<double> medians(static_cast<size_t>(resamples));
  std::vector<double> sample(values.size());
  for (double& m : medians) {
    for (double& x : sample) x = values[split_mix(state) % values.size()];
    m = median(sample);
  }
  std::sort(medians.begin(), medians.end());
  const auto at = [&](double q) {
    const size_t i = static_cast<size_t>(std::floor(q * (resamples - 1) + 0.5));
    return medians[std::min(i, medians.size() - 1)];
  };
  return {at(0.025), at(0.975)};
}

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences) {
  WilcoxonResult result;
  std::vector<double> nonzero;
  for (const double d : differences) {
    if (d == 0.0) ++result.zeros;
    else nonzero.push_back(d);
  }
  const int n = static_cast<int>(nonzero.size());
  result.n = n;
  if (n == 0) return result;
  std::sort(nonzero.begin(), nonzero.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  // Doubled mean ranks: a tie group at positions i..j-1 (0-based) gets rank (i + 1 + j) / 2.
  std::vector<int> doubled(n);
  double tie_correction = 0.0;
  for (int i = 0; i < n;) {
    int j = i + 1;
    while (j < n && std::abs(nonzero[j]) == std::abs(nonzero[i])) ++j;
    for (int k = i; k < j; ++k) doubled[k] = i + 1 + j;
    const double t = j - i;
    tie_correction += (t * t * t - t) / 48.0;
    i = j;
  }
  int doubled_plus = 0;
  for (int k = 0; k < n; ++k)
    if (nonzero[k] > 0.0) doubled_plus += doubled[k];
  const int doubled_total = n * (n + 1);
  result.w_plus = 0.5 * doubled_plus;
  result.w_minus = 0.5 * (doubled_total - doubled_plus);
  const double mean = n * (n + 1) / 4.0;

  if (n <= kWilcoxonExactLimit) {
    const std::vector<double> counts = doubled_rank_sum_counts(doubled);
    // Two-sided: every pattern whose 2 W+ is at least as far from the centre n(n+1)/2.
    const int distance = std::abs(2 * doubled_plus - doubled_total);
    double extreme = 0.0, all = 0.0;
    for (size_t s = 0; s < counts.size(); ++s) {
      all += counts[s];
      if (std::abs(2 * static_cast<int>(s) - doubled_total) >= distance) extreme += counts[s];
    }
    result.p_value = std::min(1.0, extreme / all);
    result.exact = true;
    return result;
  }
  const double variance = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_correction;
  const double z = std::max(0.0, std::abs(result.w_plus - mean) - 0.5) / std::sqrt(variance);
  result.p_value = std::min(1.0, 2.0 * normal_upper_tail(z));
  result.exact = false;
  return result;
}

}  // namespace fa
