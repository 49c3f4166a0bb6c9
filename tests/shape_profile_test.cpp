#include <gtest/gtest.h>

#include <cmath>

#include "core/covariance.hpp"
#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "segmenters/shape_profile.hpp"

namespace fa {
namespace {

TEST(ShapeProfile, SpecialConfigurationsClassifyAsThemselves) {
  for (const SpecialConfiguration& c : special_configurations()) {
    const ProfileClassification result = classify_profile(3.0 * c.point);
    EXPECT_EQ(result.profile, c.profile);
    EXPECT_NEAR(result.distance, 0.0, 1e-7);
  }
}

TEST(ShapeProfile, VoronoiBoundariesOnTheSphericalTriangle) {
  // Between (1,0,0) and (1,1,0)/sqrt2 the boundary is the bisecting direction at 22.5 degrees.
  const double pi = std::acos(-1.0);
  const double before = pi / 8 - 0.01, after = pi / 8 + 0.01;
  EXPECT_EQ(classify_profile({std::cos(before), std::sin(before), 0}).profile, ShapeProfile::Linear);
  EXPECT_EQ(classify_profile({std::cos(after), std::sin(after), 0}).profile, ShapeProfile::Flat);
  EXPECT_EQ(classify_profile({1.0, 0.9, 0.85}).profile, ShapeProfile::Sphere);
  EXPECT_EQ(classify_profile({0.1, 1.0, 0.05}).profile, ShapeProfile::Linear);  // order does not matter
}

TEST(ShapeProfile, EllipsoidsTakeTheirProfiles) {
  EXPECT_EQ(classify_profile(surface_covariance(shapes::ellipsoid(1, 1, 3, 3)).eigenvalues).profile,
            ShapeProfile::Linear);
  EXPECT_EQ(classify_profile(surface_covariance(shapes::ellipsoid(2, 2, 0.5, 3)).eigenvalues).profile,
            ShapeProfile::Flat);
  EXPECT_EQ(classify_profile(surface_covariance(shapes::ellipsoid(1, 1.1, 0.95, 3)).eigenvalues).profile,
            ShapeProfile::Sphere);
  EXPECT_EQ(profile_name(ShapeProfile::Linear), "linear");
  EXPECT_EQ(profile_name(ShapeProfile::Flat), "flat");
  EXPECT_EQ(profile_name(ShapeProfile::Sphere), "sphere");
}

TEST(ShapeProfile, InvalidEigenvaluesAreRejected) {
  EXPECT_THROW(classify_profile({0, 0, 0}), InputError);
  EXPECT_THROW(classify_profile({1, -0.5, 0}), InputError);
  EXPECT_THROW(classify_profile({1, NAN, 0}), InputError);
}

}  // namespace
}  // namespace fa
