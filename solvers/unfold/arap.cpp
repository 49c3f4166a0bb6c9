#include "solvers/unfold/arap.hpp"

#include <tbb/parallel_for.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>

#include "core/errors.hpp"
#include "metrics/stretch_metric.hpp"

namespace fa {
namespace {

// A face's 3D triangle as the gradients of its corners' hat functions in the triangle's plane:
// the Jacobian of a map is J = Σ_k uv_k g_kᵀ.
struct TriangleGradients {
  Vec2 g[3];
  double area = 0.0;  // 0: a degenerate 3D triangle, which carries no energy
};

TriangleGradients triangle_gradients(const Mesh& mesh, const Face& f) {
  const SurfaceTriangle s =
      flatten_triangle(mesh.positions[f[0]], mesh.positions[f[1]], mesh.positions[f[2]]);
  TriangleGradients result;
  if (!(s.area > 0.0) || !std::isfinite(s.area)) return result;
  const Vec2 x[3] = {Vec2::Zero(), s.q1, s.q2};
  for (int k = 0; k < 3; ++k) {
    const Vec2 w = x[(k + 2) % 3] - x[(k + 1) % 3];
    result.g[k] = Vec2(-w.y(), w.x()) / (2.0 * s.area);
  }
  result.area = s.area;
  return result;
}

// The rotation closest (Frobenius) to a 2×2 matrix: the angle of its conformal part.
Matrix2 closest_rotation(const Matrix2& j) {
  const double angle = std::atan2(j(1, 0) - j(0, 1), j(0, 0) + j(1, 1));
  Matrix2 r;
  r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return r;
}

}  // namespace

std::vector<Vec2> arap_parameterization(const Mesh& mesh, std::vector<Vec2> uv, const ArapOptions& options,
                                        const std::string& chart_name, std::span<const char> pinned_vertices) {
  if (uv.size() != static_cast<size_t>(mesh.num_vertices()))
    throw SolverError("chart '" + chart_name + "': ARAP's starting map has the wrong number of vertices");
  if (!pinned_vertices.empty() && pinned_vertices.size() != uv.size())
    throw SolverError("chart '" + chart_name + "': ARAP's pinned-vertex list has the wrong number of vertices");
  if (options.iterations <= 0) return uv;

  const int num_faces = mesh.num_faces(), num_vertices = mesh.num_vertices();
  std::vector<TriangleGradients> gradients(num_faces);
  for (int f = 0; f < num_faces; ++f) gradients[f] = triangle_gradients(mesh, mesh.faces[f]);

  // Unknowns: every vertex of a face that is not held: the pinned ones or, without any, the first
  // vertex of the first face, which fixes the translation (the rotations fix the rest). The system
  // Σ_t A_t g_k·g_l is the cotangent Laplacian, definite once a vertex is held.
  std::vector<char> held(pinned_vertices.begin(), pinned_vertices.end());
  if (held.empty()) {
    held.assign(num_vertices, 0);
    if (num_faces > 0) held[mesh.faces[0][0]] = 1;
  }
  std::vector<int> unknown(num_vertices, -1);
  int count = 0;
  for (const Face& f : mesh.faces)
    for (int v : f)
      if (!held[v] && unknown[v] < 0) unknown[v] = count++;
  if (count == 0) return uv;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(9 * num_faces);
  for (int f = 0; f < num_faces; ++f) {
    const TriangleGradients& g = gradients[f];
    if (g.area == 0.0) continue;
    for (int k = 0; k < 3; ++k)
      for (int l = 0; l < 3; ++l) {
        const int a = unknown[mesh.faces[f][k]], b = unknown[mesh.faces[f][l]];
        if (a >= 0 && b >= 0) triplets.emplace_back(a, b, g.area * g.g[k].dot(g.g[l]));
      }
  }
  Eigen::SparseMatrix<double> laplacian(count, count);
  laplacian.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success)
    throw SolverError("chart '" + chart_name + "': ARAP's Laplacian could not be factorized");

  std::vector<Matrix2> rotation(num_faces, Matrix2::Identity());
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    // Local step: each triangle's closest rotation, independently (deterministic).
    tbb::parallel_for(0, num_faces, [&](int f) {
      const TriangleGradients& g = gradients[f];
      if (g.area == 0.0) return;
      Matrix2 jacobian = Matrix2::Zero();
      for (int k = 0; k < 3; ++k) jacobian += uv[mesh.faces[f][k]] * g.g[k].transpose();
      rotation[f] = closest_rotation(jacobian);
    });
    // Global step: the map whose Jacobians are nearest those rotations, the pin where it is.
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(count, 2);
    for (int f = 0; f < num_faces; ++f) {
      const TriangleGradients& g = gradients[f];
      if (g.area == 0.0) continue;
      const Face& face = mesh.faces[f];
      Matrix2 pinned_part = Matrix2::Zero();  // the pinned corners' share of J, moved to the right side
      for (int k = 0; k < 3; ++k)
        if (unknown[face[k]] < 0) pinned_part += uv[face[k]] * g.g[k].transpose();
      for (int k = 0; k < 3; ++k)
        if (unknown[face[k]] >= 0)
          rhs.row(unknown[face[k]]) += (g.area * (rotation[f] - pinned_part) * g.g[k]).transpose();
    }
    const Eigen::MatrixX2d solution = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !solution.allFinite())
      throw SolverError("chart '" + chart_name + "': ARAP's solve failed");
    for (int v = 0; v < num_vertices; ++v)
      if (unknown[v] >= 0) uv[v] = solution.row(unknown[v]).transpose();
  }
  return uv;
}

}  // namespace fa
