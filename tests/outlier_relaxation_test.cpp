#include "solvers/optimize/outlier_relaxation.hpp"

#include <gtest/gtest.h>

#include "metrics/register.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

TEST(OutlierRelaxation, AnIsometryHasNoOutliersAndDoesNotMove) {
  UnfoldingDomain domain = unit_square_to_itself();
  const auto metric = green_lagrange();
  const UnfoldingObjective objective(domain, *metric);
  const std::vector<Vec2> before = domain.uv;
  EXPECT_EQ(relax_outlier_triangles(domain, objective, {}), 0);
  EXPECT_EQ(domain.uv, before);
}

TEST(OutlierRelaxation, UndoesACompressionAroundOneVertexAndMovesOnlyItsNeighbourhood) {
  // The centre pushed 0.9 grid spacings towards a neighbour: its triangles on that side are
  // squeezed to a tenth (Green-Lagrange ~ σ⁻⁴ there), the rest of the square is an isometry.
  UnfoldingDomain domain = unit_square_to_itself();
  const int centre = centre_of_square(domain);
  ASSERT_GE(centre, 0);
  domain.uv[centre] += Vec2(0.045, 0.0);
  ASSERT_TRUE(domain_is_embedded(domain));
  retriangulate_scaffold(domain);
  const auto metric = green_lagrange();
  const UnfoldingObjective objective(domain, *metric);
  const double squeezed = objective.total();
  const std::vector<Vec2> before = domain.uv;

  const int moved = relax_outlier_triangles(domain, objective, {});
  EXPECT_GT(moved, 0);
  EXPECT_LT(moved, 60);  // the outliers' corners and two rings, not the square
  EXPECT_TRUE(domain_is_embedded(domain));
  EXPECT_LT(objective.total(), 0.01 * squeezed);
  for (int v = 0; v < domain.num_chart_vertices; ++v)
    if ((domain.positions[v] - domain.positions[centre]).norm() > 0.25) {  // beyond three rings
      EXPECT_EQ(domain.uv[v], before[v]) << "vertex " << v;
    }

  OutlierRelaxationOptions never;
  never.rounds = 0;
  domain.uv = before;
  EXPECT_EQ(relax_outlier_triangles(domain, objective, never), 0);
  EXPECT_EQ(domain.uv, before);
}

}  // namespace
}  // namespace fa
