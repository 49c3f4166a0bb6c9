#include "solvers/unfold/lscm.hpp"

#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "core/errors.hpp"
#include "core/topology.hpp"
#include "metrics/stretch_metric.hpp"
#include "solvers/unfold/disk_topology.hpp"

namespace fa {

std::vector<Vec2> lscm_parameterization(const Mesh& mesh, const std::string& chart_name) {
  const Topology topology = build_topology(mesh);
  const std::vector<int> loop = disk_boundary_loop(mesh, topology, chart_name);
  auto farthest_from = [&](int from) {
    int best = loop[0];
    for (int v : loop)
      if ((mesh.positions[v] - mesh.positions[from]).squaredNorm() >
          (mesh.positions[best] - mesh.positions[from]).squaredNorm())
        best = v;
    return best;
  };
  const int pin_a = farthest_from(loop[0]);
  const int pin_b = farthest_from(pin_a);
  const double span = (mesh.positions[pin_b] - mesh.positions[pin_a]).norm();
  if (pin_a == pin_b || !(span > 0.0))
    throw SolverError("chart '" + chart_name + "': LSCM needs two distinct boundary vertices to pin");

  // Unknowns: (u, v) of every referenced vertex except the pins.
  const int n = mesh.num_vertices();
  std::vector<int> unknown(n, -1);
  std::vector<Vec2> uv(n, Vec2::Zero());
  uv[pin_b] = Vec2(span, 0.0);
  int count = 0;
  for (int v = 0; v < n; ++v)
    if (v != pin_a && v != pin_b && topology.vertex_faces.row_size(v) > 0) unknown[v] = count++;

  // Per triangle two residuals √A (∇v − ⊥∇u), with ∇u = Σ_k u_k g_k and g_k = ⊥(x_{k+2} − x_{k+1}) / 2A.
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<double> rhs_rows;
  int row = 0;
  for (const Face& f : mesh.faces) {
    const SurfaceTriangle s = flatten_triangle(mesh.positions[f[0]], mesh.positions[f[1]], mesh.positions[f[2]]);
    if (!(s.area > 0.0)) continue;
    const Vec2 x[3] = {Vec2::Zero(), s.q1, s.q2};
    const double weight = std::sqrt(s.area);
    double constant[2] = {0.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      const Vec2 w = x[(k + 2) % 3] - x[(k + 1) % 3];
      const Vec2 g = Vec2(-w.y(), w.x()) / (2.0 * s.area);
      const Vec2 perp_g(-g.y(), g.x());
      // residual = Σ_k v_k g_k − u_k ⊥g_k, componentwise.
      const int v = f[k];
      for (int c = 0; c < 2; ++c) {
        const double du = -weight * perp_g[c], dv = weight * g[c];
        if (unknown[v] >= 0) {
          triplets.emplace_back(row + c, 2 * unknown[v], du);
          triplets.emplace_back(row + c, 2 * unknown[v] + 1, dv);
        } else {
          constant[c] += du * uv[v].x() + dv * uv[v].y();
        }
      }
    }
    rhs_rows.push_back(-constant[0]);
    rhs_rows.push_back(-constant[1]);
    row += 2;
  }
  Eigen::SparseMatrix<double> system(row, 2 * count);
  system.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::VectorXd rhs = Eigen::Map<const Eigen::VectorXd>(rhs_rows.data(), row);
  const Eigen::SparseMatrix<double> normal = system.transpose() * system;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success)
    throw SolverError("chart '" + chart_name + "': LSCM's normal equations could not be factorized");
  const Eigen::VectorXd solution = solver.solve(system.transpose() * rhs);
  if (solver.info() != Eigen::Success || !solution.allFinite())
    throw SolverError("chart '" + chart_name + "': LSCM's solve failed");
  for (int v = 0; v < n; ++v)
    if (unknown[v] >= 0) uv[v] = Vec2(solution[2 * unknown[v]], solution[2 * unknown[v] + 1]);

  // Match the surface area and centre the map.
  double uv_area = 0.0;
  for (const Face& f : mesh.faces) uv_area += signed_area({uv[f[0]], uv[f[1]], uv[f[2]]});
  if (!(uv_area > 0.0)) throw SolverError("chart '" + chart_name + "': LSCM produced a map of non-positive area");
  const double scale = std::sqrt(surface_area(mesh) / uv_area);
  Vec2 centre = Vec2::Zero();
  int referenced = 0;
  for (int v = 0; v < n; ++v)
    if (topology.vertex_faces.row_size(v) > 0) {
      centre += uv[v];
      ++referenced;
    }
  centre /= std::max(1, referenced);
  for (int v = 0; v < n; ++v)
    if (topology.vertex_faces.row_size(v) > 0) uv[v] = scale * (uv[v] - centre);
  return uv;
}

}  // namespace fa
