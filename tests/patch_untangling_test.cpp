#include "solvers/optimize/patch_untangling.hpp"

#include <gtest/gtest.h>

#include "metrics/register.hpp"
#include "solvers/optimize/coarse_to_fine.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

int not_robust(const UnfoldingDomain& domain) {
  int count = 0;
  for (const Face& f : domain.triangles)
    count += !is_robustly_oriented({domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]});
  return count;
}

// The inner chart vertex nearest to `p` in 3D.
int vertex_near(const UnfoldingDomain& domain, const Vec2& p) {
  int best = -1;
  for (int v = 0; v < domain.num_chart_vertices; ++v)
    if (best < 0 || (domain.positions[v].head<2>() - p).norm() < (domain.positions[best].head<2>() - p).norm())
      best = v;
  return best;
}

// The 20 x 20 square mapped to itself with the inner vertices within `radius` of its centre turned
// by `angle` about it: the ring of triangles between the turned disk and the rest folds.
UnfoldingDomain square_with_twist(double radius, double angle) {
  UnfoldingDomain domain = unit_square_to_itself();
  const Vec2 centre(0.5, 0.5);
  const Eigen::Rotation2Dd turn(angle);
  for (int v = 0; v < domain.num_chart_vertices; ++v)
    if ((domain.positions[v].head<2>() - centre).norm() <= radius) domain.uv[v] = centre + turn * (domain.uv[v] - centre);
  return domain;
}

TEST(PatchUntangling, NothingToMendMovesNothing) {
  UnfoldingDomain domain = unit_square_to_itself();
  const std::vector<Vec2> before = domain.uv;
  EXPECT_TRUE(untangle_patches(domain));
  EXPECT_EQ(domain.uv, before);
}

TEST(PatchUntangling, OpensAFoldThatUntangleCannotAndMovesOnlyItsPatch) {
  // Turned by 2.2 radians, the disk of radius 0.11 (2.2 grid steps) folds 12 triangles, and
  // untangle(), one vertex at a time, cannot open them.
  const UnfoldingDomain tangled = square_with_twist(0.11, 2.2);
  ASSERT_GT(not_robust(tangled), 0);
  UnfoldingDomain by_untangle = tangled;
  EXPECT_FALSE(untangle(by_untangle, *green_lagrange(), 50));

  UnfoldingDomain domain = tangled;
  PatchUntanglingOptions options;
  options.rings = 2;
  options.max_rings = 2;
  ASSERT_TRUE(untangle_patches(domain, options));
  EXPECT_TRUE(domain_is_embedded(domain));
  EXPECT_EQ(not_robust(domain), 0);
  // The folded triangles' corners lie within one grid step (0.05) of the disk, the patch two rings
  // further, each ring one step in the grid's max norm; past that the outer ring is held and
  // nothing moves at all.
  int moved = 0;
  for (int v = 0; v < static_cast<int>(domain.uv.size()); ++v) {
    if (domain.uv[v] == tangled.uv[v]) continue;
    ++moved;
    ASSERT_LT(v, domain.num_chart_vertices);
    const double from_centre = (domain.positions[v].head<2>() - Vec2(0.5, 0.5)).lpNorm<Eigen::Infinity>();
    EXPECT_LE(from_centre, 0.11 + 3 * 0.05 + 1e-9) << "vertex " << v;
  }
  EXPECT_GT(moved, 12);
}

TEST(PatchUntangling, AFoldOfHeldVerticesIsLeftAsItWas) {
  // A boundary vertex of the chart pushed out across the scaffold: the folded triangles' corners
  // are the boundary and the square, which never move here, so nothing can be mended.
  UnfoldingDomain domain = unit_square_to_itself();
  const int corner = vertex_near(domain, {0.5, 0.0});
  domain.uv[corner] += Vec2(0.0, -10.0);
  ASSERT_GT(not_robust(domain), 0);
  const std::vector<Vec2> before = domain.uv;
  EXPECT_FALSE(untangle_patches(domain));
  EXPECT_EQ(domain.uv, before);
}

TEST(PatchUntangling, SameMapEveryTime) {
  UnfoldingDomain a = square_with_twist(0.11, 2.2), b = a;
  ASSERT_TRUE(untangle_patches(a));
  ASSERT_TRUE(untangle_patches(b));
  EXPECT_EQ(a.uv, b.uv);
}

}  // namespace
}  // namespace fa
