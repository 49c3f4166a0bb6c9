#include "core/triangle_raster.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace fa {
namespace {

//! Reference: separating axis test of the closed cell against the closed triangle (cell axes and
//! the three edge normals), cell by cell.
bool cell_touches_triangle(int x, int y, const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 corners[3] = {a, b, c};
  const Vec2 cell[4] = {Vec2(x, y), Vec2(x + 1, y), Vec2(x, y + 1), Vec2(x + 1, y + 1)};
  auto separated = [&](const Vec2& axis) {
    double tmin = 1e300, tmax = -1e300, cmin = 1e300, cmax = -1e300;
    for (const Vec2& p : corners) tmin = std::min(tmin, axis.dot(p)), tmax = std::max(tmax, axis.dot(p));
    for (const Vec2& p : cell) cmin = std::min(cmin, axis.dot(p)), cmax = std::max(cmax, axis.dot(p));
    return tmax < cmin || cmax < tmin;
  };
  if (separated(Vec2(1, 0)) || separated(Vec2(0, 1))) return false;
  for (int e = 0; e < 3; ++e) {
    const Vec2 d = corners[(e + 1) % 3] - corners[e];
    if (d.squaredNorm() > 0 && separated(Vec2(-d.y(), d.x()))) return false;
  }
  return true;
}

TEST(TriangleRaster, ConservativeCellsAreExactlyTheCellsTouched) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-3.0, 20.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 a(coordinate(random), coordinate(random)), b(coordinate(random), coordinate(random));
    const Vec2 c = trial % 10 == 0 ? Vec2(a + 0.7 * (b - a)) : Vec2(coordinate(random), coordinate(random));
    std::set<std::pair<int, int>> cells, expected;
    rasterize_conservative(a, b, c, 16, 16, [&](int x, int y) { cells.insert({x, y}); });
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x)
        if (cell_touches_triangle(x, y, a, b, c)) expected.insert({x, y});
    EXPECT_EQ(cells, expected) << trial;
  }
}

TEST(TriangleRaster, ConservativeCellsContainEveryPointOfTheTriangle) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-2.0, 34.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 a(coordinate(random), coordinate(random)), b(coordinate(random), coordinate(random));
    // Every tenth triangle is degenerate (c on the segment ab).
    const Vec2 c = trial % 10 == 0 ? Vec2(a + 0.3 * (b - a)) : Vec2(coordinate(random), coordinate(random));
    std::set<std::pair<int, int>> cells;
    rasterize_conservative(a, b, c, 32, 32, [&](int x, int y) { cells.insert({x, y}); });
    for (int s = 0; s < 3000; ++s) {
      double u = unit(random), v = unit(random);
      if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
      const Vec2 p = a + u * (b - a) + v * (c - a);
      if (p.x() < 0 || p.y() < 0 || p.x() >= 32 || p.y() >= 32) continue;
      ASSERT_TRUE(cells.count({static_cast<int>(p.x()), static_cast<int>(p.y())})) << trial;
    }
    // ... and nothing far from it: every cell touched is within the triangle's bounding box.
    const Vec2 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    for (const auto& [x, y] : cells) {
      EXPECT_TRUE(x + 1 >= lo.x() && x <= hi.x() && y + 1 >= lo.y() && y <= hi.y());
    }
  }
}

TEST(TriangleRaster, PixelCentresAreExactlyTheCentresInside) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-2.0, 18.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 a(coordinate(random), coordinate(random)), b(coordinate(random), coordinate(random)),
        c(coordinate(random), coordinate(random));
    std::set<std::pair<int, int>> seen;
    rasterize_pixel_centres(a, b, c, 16, 16, [&](int x, int y, const Vec3& w) {
      seen.insert({x, y});
      EXPECT_NEAR(w.sum(), 1.0, 1e-12);
      EXPECT_LT((w[0] * a + w[1] * b + w[2] * c - Vec2(x + 0.5, y + 0.5)).norm(), 1e-9);
    });
    auto side = [](const Vec2& p, const Vec2& q, const Vec2& r) {
      return (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    };
    const double orientation = side(a, b, c);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) {
        const Vec2 p(x + 0.5, y + 0.5);
        const double s0 = side(a, b, p) * orientation, s1 = side(b, c, p) * orientation,
                     s2 = side(c, a, p) * orientation;
        if (std::min({std::abs(s0), std::abs(s1), std::abs(s2)}) < 1e-9) continue;  // on an edge
        EXPECT_EQ(seen.count({x, y}) == 1, s0 > 0 && s1 > 0 && s2 > 0) << trial << " " << x << " " << y;
      }
  }
}

}  // namespace
}  // namespace fa
