#include "solvers/unfold/floater.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "core/errors.hpp"
#include "core/topology.hpp"
#include "solvers/unfold/disk_topology.hpp"

namespace fa {
namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Floater's shape-preserving weights of interior vertex v over its ordered ring (sum to 1), or
// nothing where they cannot keep every triangle around v open: when the angles, scaled to sum to
// 2π, give one triangle an angle of nearly π or more (a fold, such as a hole's filler lying back
// over an ear of the hole's boundary, or a very sharp cone), the flattened ring does not strictly
// surround v, and the weights put v on (or beyond) the edge opposite that angle.
std::optional<std::vector<double>> shape_preserving_weights(const Mesh& mesh, int v, const std::vector<int>& ring,
                                                            const std::string& chart_name) {
  const int d = static_cast<int>(ring.size());
  const Vec3& center = mesh.positions[v];
  std::vector<double> radius(d), angle(d);
  double total_angle = 0.0;
  for (int k = 0; k < d; ++k) {
    const Vec3 a = mesh.positions[ring[k]] - center;
    const Vec3 b = mesh.positions[ring[(k + 1) % d]] - center;
    radius[k] = a.norm();
    if (!(radius[k] > 0.0))
      throw SolverError("chart '" + chart_name + "': Floater's map is undefined at vertex " + std::to_string(v) +
                        " (zero-length edge)");
    angle[k] = std::atan2(a.cross(b).norm(), a.dot(b));
    total_angle += angle[k];
  }
  if (!(total_angle > 0.0) || !std::isfinite(total_angle))
    throw SolverError("chart '" + chart_name + "': Floater's map is undefined at vertex " + std::to_string(v) +
                      " (its one-ring has no angle)");
  std::vector<Vec2> flat(d);
  double phi = 0.0;
  for (int k = 0; k < d; ++k) {
    const double scaled = 2.0 * std::numbers::pi * angle[k] / total_angle;
    if (scaled > kMaxFlattenedAngle) return std::nullopt;
    flat[k] = radius[k] * Vec2(std::cos(phi), std::sin(phi));
    phi += scaled;
  }
  std::vector<double> weights(d, 0.0);
  constexpr double kInsideTolerance = 1e-12;
  for (int k = 0; k < d; ++k) {
    bool found = false;
    for (int l = 0; l < d && !found; ++l) {
      const int m = (l + 1) % d;
      if (l == k || m == k) continue;
      const Vec2 &a = flat[k], &b = flat[l], &c = flat[m];
      const double area = cross2(b - a, c - a);
      if (std::abs(area) <= 0.0) continue;
      // Barycentric coordinates of the origin (the flattened v) in (a, b, c).
      const double wa = cross2(b, c) / area;
      const double wb = cross2(c, a) / area;
      const double wc = cross2(a, b) / area;
      if (wa < -kInsideTolerance || wb < -kInsideTolerance || wc < -kInsideTolerance) continue;
      weights[k] += wa;
      weights[l] += wb;
      weights[m] += wc;
      found = true;
    }
    // With every flattened angle below π the ray from q_k through v leaves the ring through an
    // edge away from q_k; only rounding can miss it.
    if (!found) return std::nullopt;
  }
  for (double& w : weights) w /= d;
  return weights;
}

}  // namespace

std::vector<Vec2> circle_boundary(const Mesh& mesh, const std::vector<int>& loop, double radius,
                                  const std::string& chart_name) {
  const int n = static_cast<int>(loop.size());
  std::vector<double> arc(n + 1, 0.0);
  for (int i = 0; i < n; ++i)
    arc[i + 1] = arc[i] + (mesh.positions[loop[(i + 1) % n]] - mesh.positions[loop[i]]).norm();
  if (!(arc[n] > 0.0) || !std::isfinite(arc[n]))
    throw SolverError("chart '" + chart_name + "': its boundary has zero length");
  std::vector<Vec2> points(n);
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * std::numbers::pi * arc[i] / arc[n];
    points[i] = radius * Vec2(std::cos(phi), std::sin(phi));
  }
  return points;
}

std::vector<Vec2> floater_parameterization(const Mesh& mesh, const std::string& chart_name) {
  const Topology topology = build_topology(mesh);
  const std::vector<int> loop = disk_boundary_loop(mesh, topology, chart_name);
  const double area = surface_area(mesh);
  if (!(area > 0.0) || !std::isfinite(area))
    throw SolverError("chart '" + chart_name + "': Floater's map needs a positive surface area");

  const int num_vertices = mesh.num_vertices();
  std::vector<Vec2> uv(num_vertices, Vec2::Zero());
  std::vector<int> unknown(num_vertices, -1);
  std::vector<char> on_boundary(num_vertices, 0);
  const std::vector<Vec2> circle = circle_boundary(mesh, loop, std::sqrt(area / std::numbers::pi), chart_name);
  for (size_t i = 0; i < loop.size(); ++i) {
    uv[loop[i]] = circle[i];
    on_boundary[loop[i]] = 1;
  }
  int num_unknowns = 0;
  for (int v = 0; v < num_vertices; ++v)
    if (!on_boundary[v] && topology.vertex_faces.row_size(v) > 0) unknown[v] = num_unknowns++;

  const bool solved = solve_convex_combinations(uv, unknown, num_unknowns, [&](int v, auto& weights) {
    const std::vector<int> ring = ordered_one_ring(mesh, topology, v, chart_name);
    const std::optional<std::vector<double>> shaped = shape_preserving_weights(mesh, v, ring, chart_name);
    for (size_t k = 0; k < ring.size(); ++k) weights.emplace_back(ring[k], shaped ? (*shaped)[k] : 1.0 / ring.size());
  });
  if (!solved) throw SolverError("chart '" + chart_name + "': Floater's linear system could not be solved");
  return uv;
}

bool solve_convex_combinations(std::vector<Vec2>& uv, const std::vector<int>& unknown, int num_unknowns,
                               const std::function<void(int, std::vector<std::pair<int, double>>&)>& row_weights) {
  if (num_unknowns == 0) return true;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(num_unknowns, 2);
  std::vector<std::pair<int, double>> weights;
  for (int v = 0; v < static_cast<int>(uv.size()); ++v) {
    if (unknown[v] < 0) continue;
    weights.clear();
    row_weights(v, weights);
    double total = 0.0;
    for (const auto& [w, weight] : weights) total += weight;
    if (!(total > 0.0) || !std::isfinite(total)) return false;
    triplets.emplace_back(unknown[v], unknown[v], 1.0);
    for (const auto& [w, weight] : weights) {
      if (unknown[w] >= 0)
        triplets.emplace_back(unknown[v], unknown[w], -weight);
      else
        rhs.row(unknown[v]) += weight * uv[w].transpose();
    }
  }
  Eigen::SparseMatrix<double> matrix(num_unknowns, num_unknowns);
  matrix.setFromTriplets(triplets.begin(), triplets.end());  // sums a neighbour's repeated weights
  Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
  solver.compute(matrix);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::MatrixX2d solution = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !solution.allFinite()) return false;
  for (int v = 0; v < static_cast<int>(uv.size()); ++v)
    if (unknown[v] >= 0) uv[v] = solution.row(unknown[v]).transpose();
  return true;
}

}  // namespace fa
