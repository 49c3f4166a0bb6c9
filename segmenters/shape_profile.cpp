#include "segmenters/shape_profile.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace fa {

std::string profile_name(ShapeProfile profile) {
  switch (profile) {
    case ShapeProfile::Linear:
      return "linear";
    case ShapeProfile::Flat:
      return "flat";
    case ShapeProfile::Sphere:
      return "sphere";
  }
  return "sphere";
}

const std::array<SpecialConfiguration, 7>& special_configurations() {
  static const std::array<SpecialConfiguration, 7> configurations = [] {
    const double h = 1.0 / std::sqrt(2.0);
    const double t = 1.0 / std::sqrt(3.0);
    return std::array<SpecialConfiguration, 7>{{
        {Eigen::Vector3d(1, 0, 0), ShapeProfile::Linear},
        {Eigen::Vector3d(0, 1, 0), ShapeProfile::Linear},
        {Eigen::Vector3d(0, 0, 1), ShapeProfile::Linear},
        {Eigen::Vector3d(h, h, 0), ShapeProfile::Flat},
        {Eigen::Vector3d(h, 0, h), ShapeProfile::Flat},
        {Eigen::Vector3d(0, h, h), ShapeProfile::Flat},
        {Eigen::Vector3d(t, t, t), ShapeProfile::Sphere},
    }};
  }();
  return configurations;
}

ProfileClassification classify_profile(const Eigen::Vector3d& eigenvalues) {
  if (!eigenvalues.allFinite() || eigenvalues.minCoeff() < 0.0 || !(eigenvalues.norm() > 0.0))
    throw InputError("shape profile: covariance eigenvalues must be finite, non-negative and not all zero");
  ProfileClassification result;
  result.point = eigenvalues.normalized();
  result.distance = INFINITY;
  const auto& configurations = special_configurations();
  for (int i = 0; i < static_cast<int>(configurations.size()); ++i) {
    const double cosine = std::clamp(result.point.dot(configurations[i].point), -1.0, 1.0);
    const double distance = std::acos(cosine);
    if (distance < result.distance) {
      result.distance = distance;
      result.nearest = i;
      result.profile = configurations[i].profile;
    }
  }
  return result;
}

}  // namespace fa
