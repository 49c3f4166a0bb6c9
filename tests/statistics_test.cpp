#include "apps/pipeline/statistics.hpp"

#include <gtest/gtest.h>

namespace fa {
namespace {

TEST(Statistics, Median) {
  EXPECT_DOUBLE_EQ(median({3.0}), 3.0);
  EXPECT_DOUBLE_EQ(median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
}

TEST(Statistics, BootstrapIntervalHoldsTheMedianAndIsReproducible) {
  const std::vector<double> values = {0.9, 1.0, 1.1, 1.2, 1.4, 2.0, 0.7};
  const Interval a = bootstrap_median_interval(values), b = bootstrap_median_interval(values);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_LE(a.low, median(values));
  EXPECT_GE(a.high, median(values));
  EXPECT_GE(a.low, 0.7);
  EXPECT_LE(a.high, 2.0);
  EXPECT_LT(a.low, a.high);
  const Interval constant = bootstrap_median_interval({2.0, 2.0, 2.0});
  EXPECT_EQ(constant.low, 2.0);
  EXPECT_EQ(constant.high, 2.0);
}

// Reference p-values: scipy 1.10 `scipy.stats.wilcoxon` (exact mode without ties; mode='approx',
// correction=True, zero_method='wilcox' for the large sample) and, with ties, a brute-force count
// over all 2^7 sign patterns of the mean ranks.
TEST(Statistics, WilcoxonExactWithoutTies) {
  const WilcoxonResult all_positive = wilcoxon_signed_rank({1, 2, 3, 4, 5});
  EXPECT_EQ(all_positive.n, 5);
  EXPECT_DOUBLE_EQ(all_positive.w_plus, 15.0);
  EXPECT_DOUBLE_EQ(all_positive.w_minus, 0.0);
  EXPECT_DOUBLE_EQ(all_positive.p_value, 0.0625);  // 2 / 2^5
  EXPECT_TRUE(all_positive.exact);
  const WilcoxonResult mixed = wilcoxon_signed_rank({-0.5, 1.2, 2.0, -3.1, 4.4, 5.0, 6.3, 7.7});
  EXPECT_DOUBLE_EQ(mixed.w_plus, 31.0);
  EXPECT_DOUBLE_EQ(mixed.w_minus, 5.0);
  EXPECT_DOUBLE_EQ(mixed.p_value, 0.078125);  // 20 / 256
  // Mirrored differences: the same p, the rank sums swapped.
  const WilcoxonResult mirrored = wilcoxon_signed_rank({0.5, -1.2, -2.0, 3.1, -4.4, -5.0, -6.3, -7.7});
  EXPECT_DOUBLE_EQ(mirrored.w_plus, 5.0);
  EXPECT_DOUBLE_EQ(mirrored.p_value, mixed.p_value);
}

TEST(Statistics, WilcoxonExactWithTiesAndAZero) {
  const WilcoxonResult result = wilcoxon_signed_rank({1, 1, -2, 3, 3, 3, 4, 0});
  EXPECT_EQ(result.n, 7);
  EXPECT_EQ(result.zeros, 1);
  EXPECT_DOUBLE_EQ(result.w_plus, 25.0);  // ranks 1.5, 1.5, 5, 5, 5, 7
  EXPECT_DOUBLE_EQ(result.w_minus, 3.0);
  EXPECT_DOUBLE_EQ(result.p_value, 0.078125);  // 10 / 128 patterns
  EXPECT_TRUE(result.exact);
  const WilcoxonResult nothing = wilcoxon_signed_rank({0.0, 0.0});
  EXPECT_EQ(nothing.n, 0);
  EXPECT_DOUBLE_EQ(nothing.p_value, 1.0);
}

TEST(Statistics, WilcoxonNormalApproximationBeyondTheExactLimit) {
  std::vector<double> d;
  for (int i = 0; i < 30; ++i) d.push_back(((i * 37) % 23 - 9) / 2.0);  // one zero, many ties
  const WilcoxonResult result = wilcoxon_signed_rank(d);
  EXPECT_EQ(result.n, 29);
  EXPECT_EQ(result.zeros, 1);
  EXPECT_FALSE(result.exact);
  EXPECT_DOUBLE_EQ(result.w_plus, 273.5);
  EXPECT_DOUBLE_EQ(result.w_minus, 161.5);
  EXPECT_NEAR(result.p_value, 0.2297237289085876, 1e-12);
}

}  // namespace
}  // namespace fa
