#pragma once
// Classification of a feature shape by its covariance eigenvalues (paper §3.5, eq. 11): the
// normalized eigenvalues (alpha, beta, gamma), alpha^2 + beta^2 + gamma^2 = 1, lie on the spherical
// triangle C in the first octant, and a shape takes the profile of the nearest of C's seven special
// configurations by spherical (great-circle) distance.

#include <array>
#include <cmath>
#include <string>

#include <Eigen/Core>

namespace fa {

enum class ShapeProfile { Linear, Flat, Sphere };

//! "linear", "flat" or "sphere" (the names used in Chart::profile).
std::string profile_name(ShapeProfile profile);

struct ProfileClassification {
  ShapeProfile profile = ShapeProfile::Sphere;
  Eigen::Vector3d point = Eigen::Vector3d::Constant(1.0 / std::sqrt(3.0));  //!< the point on C
  double distance = 0.0;  //!< spherical distance to the nearest special configuration (radians)
  int nearest = 6;        //!< index into special_configurations()
};

//! The seven special configurations of C: the three linear ellipsoids (1,0,0), (0,1,0), (0,0,1),
//! the three flat ellipsoids (1,1,0)/sqrt2, (1,0,1)/sqrt2, (0,1,1)/sqrt2, and the sphere
//! (1,1,1)/sqrt3, with their profiles.
struct SpecialConfiguration {
  Eigen::Vector3d point;
  ShapeProfile profile;
};
const std::array<SpecialConfiguration, 7>& special_configurations();

//! Classifies covariance eigenvalues (any order, each >= 0, not all zero).
//! \throw InputError when the eigenvalues are negative, not finite or all zero.
ProfileClassification classify_profile(const Eigen::Vector3d& eigenvalues);

}  // namespace fa
