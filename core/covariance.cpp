#include "core/covariance.hpp"

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "core/errors.hpp"

namespace fa {

SurfaceCovariance surface_covariance(const Mesh& mesh) {
  SurfaceCovariance result;
  Vec3 first = Vec3::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Vec3& p = mesh.positions[mesh.faces[f][0]];
    const Vec3& q = mesh.positions[mesh.faces[f][1]];
    const Vec3& r = mesh.positions[mesh.faces[f][2]];
    const double area = 0.5 * (q - p).cross(r - p).norm();
    const Vec3 centroid = (p + q + r) / 3.0;
    result.area += area;
    first += area * centroid;
    second += area / 12.0 *
              (9.0 * centroid * centroid.transpose() + p * p.transpose() + q * q.transpose() + r * r.transpose());
  }
  if (!(result.area > 0.0)) throw InputError("surface covariance: the mesh has zero area");
  result.mean = first / result.area;
  result.covariance = second / result.area - result.mean * result.mean.transpose();
  result.covariance = 0.5 * (result.covariance + result.covariance.transpose());

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(result.covariance);
  // Eigen sorts ascending; we want the principal axis first.
  for (int i = 0; i < 3; ++i) {
    result.eigenvalues[i] = std::max(0.0, solver.eigenvalues()[2 - i]);
    result.axes.col(i) = solver.eigenvectors().col(2 - i);
  }
  return result;
}

}  // namespace fa
