#pragma once
// The area-weighted covariance of a triangle mesh in closed form (Gottschalk, Lin & Manocha 1996,
// "OBBTree"): the surface is thought of as sampled infinitely densely, so the mean and the second
// moments are integrals over the triangles, each of which has an exact expression in its corners.

#include <Eigen/Core>

#include "core/mesh.hpp"

namespace fa {

struct SurfaceCovariance {
  double area = 0.0;                                   //!< total surface area
  Vec3 mean = Vec3::Zero();                            //!< mu, the area centroid of the surface
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  //!< about mu, normalized by the area
  //! Eigen decomposition of `covariance`, eigenvalues sorted in decreasing order; column i of
  //! `axes` is the unit eigenvector of `eigenvalues[i]`.
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

//! Covariance of the surface of `mesh` (all faces; degenerate faces contribute nothing).
//! For a triangle (p, q, r) of area A and centroid c: the integral of x x^T over it is
//! A/12 (9 c c^T + p p^T + q q^T + r r^T).
//! \throw InputError when the mesh has zero total area.
SurfaceCovariance surface_covariance(const Mesh& mesh);

}  // namespace fa
