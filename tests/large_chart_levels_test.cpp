// The coarse level of a large chart (LargeChartOptions::nested_levels): unfolded from its
// restriction of the initial map, without a coarse level of its own unless that is asked for.
#include <gtest/gtest.h>

#include "solvers/optimize/coarse_to_fine.hpp"
#include "solvers/optimize/projected_newton.hpp"
#include "solvers/unfold/floater.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

ProjectedNewtonOptions large_chart_options(int min_triangles, bool nested) {
  ProjectedNewtonOptions options;
  options.coarse_to_fine.min_triangles = min_triangles;
  options.coarse_to_fine.large = {
      .min_triangles = 5000, .capped_triangles = 5000, .max_sweeps = 3, .outlier_rounds = 20, .max_start_ratio = 1e6};
  options.coarse_to_fine.large.nested_levels = nested;
  return options;
}

TEST(LargeChartLevels, TheCoarseLevelOfALargeChartHasNoLevelOfItsOwnUnlessAskedFor) {
  const Chart chart = finger(60, 80, 2.0);  // about 9500 triangles, no hole
  const UnfoldingDomain start =
      make_unfolding_domain(chart, floater_parameterization(chart.mesh, "finger"), ScaffoldOptions{}, "finger");
  ASSERT_GE(start.num_chart_triangles, 5000);
  const std::optional<CoarseLevel> coarse = make_coarse_level(start, large_chart_options(400, false).coarse_to_fine);
  ASSERT_TRUE(coarse.has_value());
  const int coarse_triangles = coarse->domain.num_chart_triangles;
  ASSERT_GE(coarse_triangles, 400);  // large enough for a level of its own
  ASSERT_TRUE(make_coarse_level(coarse->domain, large_chart_options(400, false).coarse_to_fine).has_value());

  const std::unique_ptr<StretchMetric> metric = green_lagrange();
  Progress quiet;
  auto unfold = [&](const ProjectedNewtonOptions& options) {
    UnfoldingDomain domain = start;
    ProjectedNewtonOptimizer(options).optimize(domain, *metric, 1, quiet);
    EXPECT_TRUE(domain_is_embedded(domain));
    return domain.uv;
  };
  const std::vector<Vec2> flat = unfold(large_chart_options(400, false));
  // The same map as when the coarse level is too small for a level of its own.
  EXPECT_EQ(flat, unfold(large_chart_options(coarse_triangles + 1, false)));
  EXPECT_NE(flat, unfold(large_chart_options(400, true)));
}

}  // namespace
}  // namespace fa
