#include "solvers/optimize/outer_boundary_prolongation.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "solvers/optimize/optimizer.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

// A flat square of 40 × 40 cells with a notch one cell wide cut from its top edge down to y = 0.25,
// mapped to itself; as the coarse optimum of such an outline would, the samples (every
// `spacing`-th outer boundary vertex) right of the notch are moved left so that its sides come
// within `gap` of each other.
struct Notch {
  UnfoldingDomain domain;
  std::vector<char> fixed;
};

Notch pressed_notch(int spacing, double gap) {
  const Mesh square = shapes::grid(40, 40, 1.0, 1.0);
  std::vector<int> faces;
  for (int f = 0; f < square.num_faces(); ++f) {
    Vec3 centroid = Vec3::Zero();
    for (int v : square.faces[f]) centroid += square.positions[v] / 3.0;
    if (!(centroid.x() > 0.5 && centroid.x() < 0.525 && centroid.y() > 0.25)) faces.push_back(f);
  }
  const Chart chart = chart_of(extract_submesh(square, faces).mesh);
  std::vector<Vec2> identity;
  for (const Vec3& p : chart.mesh.positions) identity.push_back(p.head<2>());
  Notch notch{make_unfolding_domain(chart, identity, ScaffoldOptions{}, "notch"), {}};
  notch.fixed.assign(notch.domain.num_chart_vertices, 0);
  const std::vector<int>& loop = notch.domain.outer_boundary;
  for (size_t i = 0; i < loop.size(); i += spacing) notch.fixed[loop[i]] = 1;
  for (int v = 0; v < notch.domain.num_chart_vertices; ++v)
    if (notch.domain.uv[v].x() > 0.52) notch.domain.uv[v].x() -= 0.025 - gap;
  return notch;
}

int outer_boundary_crossings(const UnfoldingDomain& domain) {
  const std::vector<int>& loop = domain.outer_boundary;
  std::vector<std::array<int, 2>> edges;
  for (size_t i = 0; i < loop.size(); ++i) edges.push_back({loop[i], loop[(i + 1) % loop.size()]});
  return count_segment_crossings(domain.uv, edges);
}

TEST(OuterBoundaryProlongation, BendsLessWhereTheCurveCrossesANarrowNotchAndNowhereElse) {
  Notch plain = pressed_notch(6, 0.002);
  ASSERT_FALSE(plain.domain.outer_boundary.empty());
  std::vector<char> plain_fixed = plain.fixed;
  ASSERT_TRUE(place_outer_boundary(plain.domain, plain_fixed, 0));
  ASSERT_GT(outer_boundary_crossings(plain.domain), 0) << "the full curve should cross the pressed notch";

  Notch damped = pressed_notch(6, 0.002);
  std::vector<char> damped_fixed = damped.fixed;
  ASSERT_TRUE(place_outer_boundary(damped.domain, damped_fixed, 30));
  EXPECT_EQ(outer_boundary_crossings(damped.domain), 0);
  EXPECT_EQ(damped_fixed, plain_fixed);  // every outer boundary vertex placed
  int moved = 0, kept = 0;
  for (int v : damped.domain.outer_boundary) {
    if (damped.fixed[v]) {
      EXPECT_EQ(damped.domain.uv[v], plain.domain.uv[v]);  // the samples stay
      continue;
    }
    // Far from the notch the stretches are the full curve, bit for bit.
    if (std::abs(damped.domain.positions[v].x() - 0.51) > 0.2) {
      EXPECT_EQ(damped.domain.uv[v], plain.domain.uv[v]);
      ++kept;
    }
    moved += damped.domain.uv[v] != plain.domain.uv[v];
  }
  EXPECT_GT(moved, 0);
  EXPECT_GT(kept, 50);
}

TEST(OuterBoundaryProlongation, AWideNotchIsTheFullCurveWithOrWithoutDamping) {
  Notch plain = pressed_notch(6, 0.025), damped = pressed_notch(6, 0.025);
  std::vector<char> plain_fixed = plain.fixed, damped_fixed = damped.fixed;
  ASSERT_TRUE(place_outer_boundary(plain.domain, plain_fixed, 0));
  ASSERT_TRUE(place_outer_boundary(damped.domain, damped_fixed, 30));
  EXPECT_EQ(outer_boundary_crossings(plain.domain), 0);
  EXPECT_EQ(plain.domain.uv, damped.domain.uv);
}

TEST(OuterBoundaryProlongation, NoFixedVertexIsAFailure) {
  Notch notch = pressed_notch(6, 0.025);
  std::vector<char> none(notch.domain.num_chart_vertices, 0);
  EXPECT_FALSE(place_outer_boundary(notch.domain, none, 30));
}

TEST(OuterBoundaryProlongation, HalvingsOutOfRangeAreAConfigError) {
  register_solvers();
  for (const char* bad : {"prolongation_boundary_halvings: -1", "large_chart_boundary_halvings: 61"})
    EXPECT_THROW(OptimizerRegistry::instance().create(
                     YAML::Load(std::string("{name: projected-newton, ") + bad + "}"), "optimizer"),
                 ConfigError)
        << bad;
  EXPECT_NO_THROW(OptimizerRegistry::instance().create(
      YAML::Load("{name: projected-newton, prolongation_boundary_halvings: 30, large_chart_boundary_halvings: 0}"),
      "optimizer"));
}

}  // namespace
}  // namespace fa
