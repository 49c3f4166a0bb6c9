#include "solvers/coarse_to_fine.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "metrics/register.hpp"
#include "solvers/floater.hpp"
#include "solvers/projected_newton.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

std::unique_ptr<StretchMetric> green_lagrange() {
  register_metrics();
  return StretchMetricRegistry::instance().create(YAML::Node("green-lagrange"), "metric");
}

UnfoldingDomain floater_domain(const Chart& chart) {
  return make_unfolding_domain(chart, floater_parameterization(chart.mesh, "chart"), ScaffoldOptions{},
                               "chart");
}

CoarseToFineOptions small_charts_too() {
  CoarseToFineOptions options;
  options.min_triangles = 1000;
  return options;
}

TEST(CoarseToFine, CoarseLevelIsAnEmbeddingAndProlongingItReproducesTheInitialMap) {
  const Chart chart = wavy_patch_with_filled_hole(30);  // 1800 faces, a filled hole
  UnfoldingDomain fine = floater_domain(chart);
  const std::vector<Vec2> initial = fine.uv;
  const std::optional<CoarseLevel> coarse = make_coarse_level(fine, small_charts_too());
  ASSERT_TRUE(coarse.has_value());
  EXPECT_TRUE(domain_is_embedded(coarse->domain));
  EXPECT_LT(coarse->domain.num_chart_triangles, fine.num_chart_triangles / 4);
  EXPECT_GT(coarse->domain.num_chart_triangles, fine.num_chart_triangles / 40);
  // The coarse level's map is the initial map's restriction, and barycentric coordinates in a
  // triangle of that plane give every point back.
  ASSERT_TRUE(prolong(*coarse, fine));
  for (int v = 0; v < fine.num_chart_vertices; ++v)
    if (fine.movable[v]) {
      EXPECT_NEAR((fine.uv[v] - initial[v]).norm(), 0.0, 1e-9) << "vertex " << v;
    }
}

TEST(CoarseToFine, NoCoarseLevelBelowTheSizeOrForANonConvexBoundary) {
  const Chart chart = wavy_patch_with_filled_hole(30);
  EXPECT_FALSE(make_coarse_level(floater_domain(chart), CoarseToFineOptions{}).has_value());  // 1800 < 4000
  // A flat L-shape mapped to itself.
  const Mesh square = shapes::grid(40, 40, 2.0, 2.0);
  std::vector<int> faces;
  for (int f = 0; f < square.num_faces(); ++f) {
    Vec3 centroid = Vec3::Zero();
    for (int v : square.faces[f]) centroid += square.positions[v] / 3.0;
    if (centroid.x() < 1.0 || centroid.y() < 1.0) faces.push_back(f);
  }
  const Chart l_shape = chart_of(extract_submesh(square, faces).mesh);
  std::vector<Vec2> identity;
  for (const Vec3& p : l_shape.mesh.positions) identity.push_back(p.head<2>());
  const UnfoldingDomain domain = make_unfolding_domain(l_shape, identity, ScaffoldOptions{}, "L");
  ASSERT_GE(domain.num_chart_triangles, 1000);
  EXPECT_FALSE(make_coarse_level(domain, small_charts_too()).has_value());
}

OptimizationReport optimize(UnfoldingDomain& domain, int min_triangles) {
  ProjectedNewtonOptions options;
  options.coarse_to_fine.min_triangles = min_triangles;
  Progress quiet;
  return ProjectedNewtonOptimizer(options).optimize(domain, *green_lagrange(), 1, quiet);
}

TEST(CoarseToFine, ProjectedNewtonFromTheCoarseLevelIsFlipFreeNoWorseAndSooner) {
  const Chart chart = wavy_patch_with_filled_hole(30);
  UnfoldingDomain plain = floater_domain(chart), coarse_to_fine = plain;
  const OptimizationReport plain_report = optimize(plain, 0);
  const OptimizationReport report = optimize(coarse_to_fine, 1000);
  EXPECT_TRUE(domain_is_embedded(coarse_to_fine));
  EXPECT_DOUBLE_EQ(report.initial_energy, plain_report.initial_energy);  // Floater's map, not the coarse one
  EXPECT_LE(report.final_energy, plain_report.final_energy * (1.0 + 1e-3));
  EXPECT_LT(report.sweeps, plain_report.sweeps);
}

TEST(CoarseToFine, SameMapForOneAndTwoThreads) {
  const Chart chart = wavy_patch_with_filled_hole(30);
  const UnfoldingDomain start = floater_domain(chart);
  std::vector<Vec2> uv[2];
  for (int threads = 1; threads <= 2; ++threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    UnfoldingDomain domain = start;
    optimize(domain, 1000);
    uv[threads - 1] = domain.uv;
  }
  EXPECT_EQ(uv[0], uv[1]);
}

}  // namespace
}  // namespace fa
