// The coarse level of a large chart (LargeChartOptions::nested_levels): unfolded from its
// restriction of the initial map, without a coarse level of its own unless that is asked for.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/topology.hpp"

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
  const std::optional<CoarseLevel> coarse =
      make_coarse_level(start, large_chart_options(400, false).coarse_to_fine);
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

// A chart with a hole: its coarse level has no filler, so two boundary loops; the outer one is
// the fine outer boundary's kept vertices in order, and the level can have a level of its own.
TEST(LargeChartLevels, TheCoarseLevelOfAChartWithAHoleKnowsItsOuterBoundary) {
  const Chart chart = wavy_patch_with_filled_hole(60);
  const UnfoldingDomain start =
      make_unfolding_domain(chart, floater_parameterization(chart.mesh, "patch"), ScaffoldOptions{}, "patch");
  ASSERT_FALSE(start.outer_boundary.empty());
  const std::optional<CoarseLevel> coarse =
      make_coarse_level(start, large_chart_options(400, false).coarse_to_fine);
  ASSERT_TRUE(coarse.has_value());
  const UnfoldingDomain& level = coarse->domain;
  ASSERT_GE(level.num_chart_triangles, 400);
  Mesh coarse_chart;
  coarse_chart.positions = level.positions;
  coarse_chart.faces.assign(level.triangles.begin(), level.triangles.begin() + level.num_chart_triangles);
  const std::vector<std::vector<int>> loops = boundary_loops(coarse_chart, build_topology(coarse_chart));
  ASSERT_EQ(loops.size(), 2u);  // the outer boundary and the hole's
  // The outer one, as the fine chart's kept vertices in their order, up to where the loop starts.
  std::vector<int> kept_outer;
  for (int v : start.outer_boundary)
    for (int c = 0; c < static_cast<int>(coarse->fine_vertex.size()); ++c)
      if (coarse->fine_vertex[c] == v) kept_outer.push_back(c);
  EXPECT_EQ(level.outer_boundary, kept_outer);
  bool found = false;
  for (std::vector<int> loop : loops) {
    if (loop.size() != kept_outer.size()) continue;
    const auto first = std::find(loop.begin(), loop.end(), kept_outer.front());
    if (first == loop.end()) continue;
    std::rotate(loop.begin(), first, loop.end());
    found = found || loop == kept_outer;
  }
  EXPECT_TRUE(found);
  EXPECT_TRUE(make_coarse_level(level, large_chart_options(400, false).coarse_to_fine).has_value());
}

// Optimizer::begin: the start decides whether a large chart's iterations are capped, and what
// they are expected to cost; begin() then finish() is optimize().
TEST(LargeChartLevels, TheStartSaysWhatTheIterationsCost) {
  const Chart chart = finger(60, 80, 2.0);
  const UnfoldingDomain start =
      make_unfolding_domain(chart, floater_parameterization(chart.mesh, "finger"), ScaffoldOptions{}, "finger");
  const double triangles = start.num_chart_triangles;
  const std::unique_ptr<StretchMetric> metric = green_lagrange();
  Progress quiet;
  ProjectedNewtonOptions capped = large_chart_options(400, false);
  ProjectedNewtonOptions uncapped = capped;
  uncapped.coarse_to_fine.large.capped_triangles = start.num_chart_triangles + 1;
  for (const auto& [options, iterations] : {std::pair{capped, 3}, std::pair{uncapped, 30}}) {
    const ProjectedNewtonOptimizer optimizer(options);
    UnfoldingDomain two_steps = start;
    const std::unique_ptr<PendingOptimization> pending = optimizer.begin(two_steps, *metric, 1, quiet);
    EXPECT_EQ(pending->expected_cost(), triangles * iterations);
    const OptimizationReport report = pending->finish(quiet);
    UnfoldingDomain one_step = start;
    const OptimizationReport whole = optimizer.optimize(one_step, *metric, 1, quiet);
    EXPECT_TRUE(domain_is_embedded(two_steps));
    EXPECT_EQ(two_steps.uv, one_step.uv);
    EXPECT_EQ(report.sweeps, whole.sweeps);
    EXPECT_EQ(report.initial_energy, whole.initial_energy);
    EXPECT_EQ(report.final_energy, whole.final_energy);
    if (iterations == 3) EXPECT_LE(report.sweeps, 3);
    else EXPECT_GT(report.sweeps, 3);
  }
}

// LargeChartOptions::tolerance: a large chart's iterations stop at the looser tolerance, a smaller
// chart's and a large chart's coarse level's at the optimizer's.
TEST(LargeChartLevels, TheLargeChartsToleranceStopsTheFineIterationsOnly) {
  const Chart chart = finger(60, 80, 2.0);
  const UnfoldingDomain start =
      make_unfolding_domain(chart, floater_parameterization(chart.mesh, "finger"), ScaffoldOptions{}, "finger");
  const std::unique_ptr<StretchMetric> metric = green_lagrange();
  Progress quiet;
  auto unfold = [&](ProjectedNewtonOptions options, double tolerance, OptimizationReport* report = nullptr) {
    options.coarse_to_fine.large.tolerance = tolerance;
    UnfoldingDomain domain = start;
    const OptimizationReport result = ProjectedNewtonOptimizer(options).optimize(domain, *metric, 1, quiet);
    EXPECT_TRUE(domain_is_embedded(domain));
    if (report) *report = result;
    return domain.uv;
  };
  // Uncapped: the looser tolerance ends the iterations sooner, a little higher.
  ProjectedNewtonOptions uncapped = large_chart_options(400, false);
  uncapped.coarse_to_fine.large.capped_triangles = start.num_chart_triangles + 1;
  OptimizationReport tight, loose;
  unfold(uncapped, 0.0, &tight);
  unfold(uncapped, 3e-2, &loose);
  EXPECT_LT(loose.sweeps, tight.sweeps);
  EXPECT_GE(loose.final_energy, tight.final_energy);
  EXPECT_LT(loose.final_energy, 1.5 * tight.final_energy);

  // A chart below the large size does not see it.
  ProjectedNewtonOptions small = uncapped;
  small.coarse_to_fine.large.min_triangles = start.num_chart_triangles + 1;
  EXPECT_EQ(unfold(small, 0.0), unfold(small, 3e-2));

  // Nor does a coarse level that is a large chart itself (and not capped): with no fine iterations
  // left, the map is the coarse optimum carried over, the same for any large-chart tolerance.
  const std::optional<CoarseLevel> coarse = make_coarse_level(start, uncapped.coarse_to_fine);
  ASSERT_TRUE(coarse.has_value());
  ProjectedNewtonOptions nested = large_chart_options(400, false);
  nested.coarse_to_fine.large.min_triangles = coarse->domain.num_chart_triangles;
  nested.coarse_to_fine.large.capped_triangles = coarse->domain.num_chart_triangles + 1;
  nested.coarse_to_fine.large.max_sweeps = 0;
  EXPECT_EQ(unfold(nested, 0.0), unfold(nested, 3e-2));
}

}  // namespace
}  // namespace fa
