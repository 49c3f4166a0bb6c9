#include <gtest/gtest.h>

#include <cmath>

#include "core/covariance.hpp"
#include "core/errors.hpp"
#include "core/shapes.hpp"

namespace fa {
namespace {

TEST(Covariance, UnitSquareMatchesTheContinuousMoments) {
  // A uniform unit square: mean (1/2, 1/2, 0), variance 1/12 along x and y, 0 along z.
  const SurfaceCovariance c = surface_covariance(shapes::grid(3, 5, 1.0, 1.0));
  EXPECT_NEAR(c.area, 1.0, 1e-12);
  EXPECT_NEAR((c.mean - Vec3(0.5, 0.5, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.covariance(0, 0), 1.0 / 12.0, 1e-12);
  EXPECT_NEAR(c.covariance(1, 1), 1.0 / 12.0, 1e-12);
  EXPECT_NEAR(c.covariance(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(c.covariance(2, 2), 0.0, 1e-12);
}

TEST(Covariance, IndependentOfTheTriangulation) {
  // The closed form integrates exactly, so a coarse and a fine grid of one rectangle agree.
  const SurfaceCovariance coarse = surface_covariance(shapes::grid(1, 1, 3.0, 1.0));
  const SurfaceCovariance fine = surface_covariance(shapes::grid(17, 9, 3.0, 1.0));
  EXPECT_NEAR((coarse.covariance - fine.covariance).norm(), 0.0, 1e-12);
  EXPECT_NEAR(coarse.covariance(0, 0), 9.0 / 12.0, 1e-12);
  EXPECT_NEAR(coarse.eigenvalues[0], 9.0 / 12.0, 1e-12);
  EXPECT_NEAR(std::abs(coarse.axes.col(0).x()), 1.0, 1e-12);
}

TEST(Covariance, SphereSurfaceHasVarianceOneThirdPerAxis) {
  // Uniform measure on the unit sphere: E[x^2] = 1/3 on every axis; the icosphere's is a bit less.
  Mesh sphere = shapes::icosphere(4);
  const Vec3 shift(1.0, -2.0, 0.5);
  for (Vec3& p : sphere.positions) p += shift;
  const SurfaceCovariance c = surface_covariance(sphere);
  EXPECT_NEAR((c.mean - shift).norm(), 0.0, 1e-9);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c.eigenvalues[i], 1.0 / 3.0, 3e-3);
  EXPECT_NEAR(c.covariance(0, 1), 0.0, 1e-9);
}

TEST(Covariance, ScaledAxesOrderTheEigenvectors) {
  const SurfaceCovariance c = surface_covariance(shapes::ellipsoid(0.5, 1.0, 3.0, 3));
  EXPECT_GT(c.eigenvalues[0], c.eigenvalues[1]);
  EXPECT_GT(c.eigenvalues[1], c.eigenvalues[2]);
  EXPECT_NEAR(std::abs(c.axes.col(0).z()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(c.axes.col(2).x()), 1.0, 1e-9);
}

TEST(Covariance, ZeroAreaIsAnInputError) {
  Mesh flat;
  flat.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)};
  flat.faces = {{0, 1, 2}};
  EXPECT_THROW(surface_covariance(flat), InputError);
}

}  // namespace
}  // namespace fa
