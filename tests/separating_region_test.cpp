#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/shapes_revolution.hpp"
#include "segmenters/separating_region.hpp"

namespace fa {
namespace {

std::vector<double> height_field(const Mesh& mesh) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Vec3& p : mesh.positions) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  std::vector<double> f;
  for (const Vec3& p : mesh.positions) f.push_back((p.z() - lo) / (hi - lo));
  return f;
}

TEST(BandAreas, SumToTheSurfaceAreaAndFollowArchimedesOnASphere) {
  // On the unit sphere the zone between two heights has area 2 pi (h2 - h1): with f linear in z,
  // every band has the same area (up to the polyhedral approximation).
  const Mesh sphere = shapes::icosphere(5);
  const std::vector<double> areas = band_areas(sphere, height_field(sphere), 50);
  EXPECT_NEAR(std::accumulate(areas.begin(), areas.end(), 0.0), surface_area(sphere), 1e-9);
  const double expected = surface_area(sphere) / 50;
  for (double a : areas) EXPECT_NEAR(a / expected, 1.0, 0.05);
}

TEST(BandAreas, ExactOnASingleTriangle) {
  // f = x on the triangle (0,0),(1,0),(0,1): the area with x <= t is 1/2 - (1-t)^2/2.
  Mesh triangle;
  triangle.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  triangle.faces = {{0, 1, 2}};
  const std::vector<double> areas = band_areas(triangle, {0.0, 1.0, 0.0}, 4);
  for (int i = 0; i < 4; ++i) {
    const double t0 = i / 4.0, t1 = (i + 1) / 4.0;
    EXPECT_NEAR(areas[i], 0.5 * ((1 - t0) * (1 - t0) - (1 - t1) * (1 - t1)), 1e-12);
  }
}

TEST(GaussianSmooth, SpreadsASpikeAndKeepsLinesThroughZeroLinear) {
  std::vector<double> spike(81, 0.0);
  spike[40] = 1.0;
  const std::vector<double> smoothed = gaussian_smooth(spike, 30);
  EXPECT_NEAR(std::accumulate(smoothed.begin(), smoothed.end(), 0.0), 1.0, 1e-12);
  // Binomial passes: variance N/2 = 15 bands^2.
  double variance = 0.0;
  for (int i = 0; i < 81; ++i) variance += smoothed[i] * (i - 40) * (i - 40);
  EXPECT_NEAR(variance, 15.0, 1e-6);
  // A cone-like start A(x) = c x stays exactly linear up to the first band (odd continuation).
  std::vector<double> line(40);
  for (int i = 0; i < 40; ++i) line[i] = 0.5 * (i + 0.5);
  const std::vector<double> line_smoothed = gaussian_smooth(line, 30);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(line_smoothed[i], line[i], 1e-12);
  const std::vector<double> d2 = second_derivative(line_smoothed);
  for (int i = 1; i < 10; ++i) EXPECT_NEAR(d2[i], 0.0, 1e-12);
}

TEST(SecondDerivative, OfAParabolaIsConstant) {
  std::vector<double> parabola(10);
  for (int i = 0; i < 10; ++i) parabola[i] = 0.5 * i * i;
  const std::vector<double> d2 = second_derivative(parabola);
  EXPECT_EQ(d2.front(), 0.0);
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(d2[i], 1.0, 1e-12);
}

TEST(SeparatingLevel, FindsWhereAThinArmJoinsAWideBody) {
  // Along z: a thin tube (radius 0.1) for z in [0, 0.6], a flat shoulder to a wider body (radius
  // 0.25) that closes like a hemisphere (constant band area, by Archimedes). With f = z the band
  // areas jump where the tube meets the body; the smoothed A'' peaks a few filter widths (sigma =
  // sqrt(N/2) bands) before the jump, on the tube.
  std::vector<double> z{0.0}, r{0.0};
  for (int i = 1; i < 200; ++i) {
    const double t = i / 200.0;
    z.push_back(t);
    r.push_back(t < 0.6 ? 0.1 : t < 0.75 ? 0.25 : 0.25 * std::sqrt(1.0 - std::pow((t - 0.75) / 0.25, 2)));
  }
  z.push_back(1.0);
  r.push_back(0.0);
  const Mesh shape = shapes::surface_of_revolution(z, r, 48);
  const std::vector<double> f = height_field(shape);
  const SeparatingLevel level = find_separating_level(shape, f, {});
  EXPECT_GT(level.level, 0.6 - 3 * std::sqrt(15.0) / 100);
  EXPECT_LT(level.level, 0.6);
  EXPECT_GT(level.curvature, 0.0);

  const std::vector<int> region = separating_region_faces(shape, f, level.level, 0.02);
  ASSERT_FALSE(region.empty());
  for (int face : region) {
    double lo = 1, hi = 0;
    for (int v : shape.faces[face]) lo = std::min(lo, f[v]), hi = std::max(hi, f[v]);
    EXPECT_GE(hi, level.level - 0.02);
    EXPECT_LE(lo, level.level + 0.02);
  }
}

TEST(SeparatingLevel, NormalizedDistancesRejectUnreachableVertices) {
  const Mesh sphere = shapes::icosphere(1);
  std::vector<double> d(sphere.num_vertices(), 2.0);
  d[0] = 0.0;
  const std::vector<double> f = normalized_distances(sphere, d);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[1], 1.0);
  d[3] = INFINITY;
  EXPECT_THROW(normalized_distances(sphere, d), TopologyError);
}

}  // namespace
}  // namespace fa
