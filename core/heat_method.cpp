#include "core/heat_method.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

// Cotangent of the angle between u and v; 0 for a degenerate corner, which then adds nothing.
double cotangent(const Vec3& u, const Vec3& v) {
  const double sine = u.cross(v).norm();
  return sine > 1e-300 ? u.dot(v) / sine : 0.0;
}

}  // namespace

HeatMethodSolver::~HeatMethodSolver() = default;

HeatMethodSolver::HeatMethodSolver(const Mesh& mesh, const HeatMethodOptions& options)
    : positions_(mesh.positions), faces_(mesh.faces), mass_(vertex_areas(mesh)) {
  const int n = mesh.num_vertices();
  const Topology topology = build_topology(mesh);
  isolated_.assign(n, 0);
  for (int v = 0; v < n; ++v) isolated_[v] = topology.vertex_faces.row_size(v) == 0;
  on_boundary_.assign(n, 0);
  bool has_boundary = false;
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.is_boundary_edge(e)) {
      on_boundary_[topology.edges[e][0]] = on_boundary_[topology.edges[e][1]] = 1;
      has_boundary = true;
    }
  const ComponentLabels components = connected_components(mesh);
  vertex_component_.assign(n, -1);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (const int v : mesh.faces[f]) vertex_component_[v] = components.face_component[f];
  component_mass_.assign(components.count, 0.0);
  for (int v = 0; v < n; ++v)
    if (vertex_component_[v] >= 0) component_mass_[vertex_component_[v]] += mass_[v];

  double edge_length_sum = 0.0;
  for (const auto& [a, b] : topology.edges) edge_length_sum += (mesh.positions[a] - mesh.positions[b]).norm();
  const double h = topology.num_edges() > 0 ? edge_length_sum / topology.num_edges() : 1.0;
  time_step_ = options.time_factor * h * h;

  // Positive semidefinite cotan Laplacian: L_ij = -(cot alpha_ij + cot beta_ij) / 2.
  std::vector<Triplet> laplacian_entries;
  laplacian_entries.reserve(12 * faces_.size());
  for (const Face& face : faces_)
    for (int k = 0; k < 3; ++k) {
      const int i = face[k], j = face[(k + 1) % 3], o = face[(k + 2) % 3];
      if (i == j) continue;
      const double w = 0.5 * cotangent(positions_[i] - positions_[o], positions_[j] - positions_[o]);
      laplacian_entries.emplace_back(i, j, -w);
      laplacian_entries.emplace_back(j, i, -w);
      laplacian_entries.emplace_back(i, i, w);
      laplacian_entries.emplace_back(j, j, w);
    }
  SparseMatrix laplacian(n, n);
  laplacian.setFromTriplets(laplacian_entries.begin(), laplacian_entries.end());
  // Isolated vertices get an identity row so every matrix stays definite.
  SparseMatrix mass(n, n), unit_isolated(n, n);
  std::vector<Triplet> mass_entries, isolated_entries;
  for (int v = 0; v < n; ++v) {
    mass_entries.emplace_back(v, v, mass_[v]);
    if (isolated_[v]) isolated_entries.emplace_back(v, v, 1.0);
  }
  mass.setFromTriplets(mass_entries.begin(), mass_entries.end());
  unit_isolated.setFromTriplets(isolated_entries.begin(), isolated_entries.end());

  const auto factor = [](const SparseMatrix& matrix, const char* what) {
    auto factorization = std::make_unique<Factorization>(matrix);
    if (factorization->info() != Eigen::Success)
      throw SolverError(std::string("heat method: factorization of the ") + what + " failed");
    return factorization;
  };
  const SparseMatrix heat = mass + time_step_ * laplacian + unit_isolated;
  heat_neumann_ = factor(heat, "heat-flow matrix");
  if (has_boundary) {
    // u = 0 on the boundary: boundary rows and columns become the identity.
    SparseMatrix dirichlet = heat;
    dirichlet.prune([&](Eigen::Index row, Eigen::Index col, double) { return !on_boundary_[row] && !on_boundary_[col]; });
    std::vector<Triplet> unit_boundary;
    for (int v = 0; v < n; ++v)
      if (on_boundary_[v]) unit_boundary.emplace_back(v, v, 1.0);
    SparseMatrix boundary_identity(n, n);
    boundary_identity.setFromTriplets(unit_boundary.begin(), unit_boundary.end());
    heat_dirichlet_ = factor(dirichlet + boundary_identity, "Dirichlet heat-flow matrix");
  }
  // L is singular (constants); the shift by 1e-10 M / h^2 is far below its smallest nonzero
  // eigenvalue (~ h^2 / diameter^2 relative to M) and the right-hand side is made orthogonal to
  // the constants, so the solution is the Neumann one up to a constant per component.
  poisson_ = factor(laplacian + (1e-10 / (h * h)) * mass + unit_isolated, "cotan Laplacian");
}

std::vector<double> HeatMethodSolver::distances(std::span<const int> sources) const {
  check_geodesic_sources(sources, isolated_);
  const int n = num_vertices();
  Eigen::VectorXd impulse = Eigen::VectorXd::Zero(n);
  for (const int s : sources) impulse[s] = mass_[s];
  Eigen::VectorXd heat = heat_neumann_->solve(impulse);
  if (heat_dirichlet_) {
    for (int v = 0; v < n; ++v)
      if (on_boundary_[v]) impulse[v] = 0.0;
    heat = 0.5 * (heat + heat_dirichlet_->solve(impulse));
  }

  // Divergence of the unit field X = -grad u / |grad u|, integrated over each vertex's region.
  Eigen::VectorXd divergence = Eigen::VectorXd::Zero(n);
  for (const Face& face : faces_) {
    const Vec3 &p0 = positions_[face[0]], &p1 = positions_[face[1]], &p2 = positions_[face[2]];
    const Vec3 normal = (p1 - p0).cross(p2 - p0);
    const double double_area = normal.norm();
    if (double_area <= 0.0) continue;
    const Vec3 unit_normal = normal / double_area;
    // grad u = sum_i u_i (N x e_i) / (2A), e_i the edge opposite corner i, counter-clockwise.
    const Vec3 gradient = (heat[face[0]] * unit_normal.cross(p2 - p1) + heat[face[1]] * unit_normal.cross(p0 - p2) +
                           heat[face[2]] * unit_normal.cross(p1 - p0)) /
                          double_area;
    const double length = gradient.norm();
    if (!(length > 0.0)) continue;
    const Vec3 field = -gradient / length;
    for (int k = 0; k < 3; ++k) {
      const int i = face[k];
      const Vec3& pi = positions_[i];
      const Vec3& pj = positions_[face[(k + 1) % 3]];
      const Vec3& pk = positions_[face[(k + 2) % 3]];
      const double cot_k = cotangent(pi - pk, pj - pk);  // angle opposite edge ij
      const double cot_j = cotangent(pi - pj, pk - pj);  // angle opposite edge ik
      divergence[i] += 0.5 * (cot_k * (pj - pi).dot(field) + cot_j * (pk - pi).dot(field));
    }
  }
  // Remove the part along the constants of each component (the Poisson problem's compatibility).
  std::vector<double> component_total(component_mass_.size(), 0.0);
  for (int v = 0; v < n; ++v)
    if (vertex_component_[v] >= 0) component_total[vertex_component_[v]] += divergence[v];
  for (int v = 0; v < n; ++v) {
    const int c = vertex_component_[v];
    if (c >= 0 && component_mass_[c] > 0.0) divergence[v] -= component_total[c] / component_mass_[c] * mass_[v];
  }
  // Delta phi = div X with Delta = -L.
  const Eigen::VectorXd phi = poisson_->solve(-divergence);

  // phi is a distance up to a constant: shift each component with a source so its smallest value is
  // zero (Crane et al.). Not phi at the source: a sliver triangle at the source gives that one vertex
  // a spike in the divergence, and shifting by it zeroed whole regions of the bunny.
  std::vector<char> has_source(component_mass_.size(), 0);
  for (const int s : sources) has_source[vertex_component_[s]] = 1;
  std::vector<double> offset(component_mass_.size(), kUnreachable);
  for (int v = 0; v < n; ++v) {
    const int c = vertex_component_[v];
    if (c >= 0 && has_source[c]) offset[c] = std::min(offset[c], phi[v]);
  }
  std::vector<double> distance(n, kUnreachable);
  for (int v = 0; v < n; ++v) {
    const int c = vertex_component_[v];
    if (c >= 0 && has_source[c]) distance[v] = phi[v] - offset[c];
  }
  for (const int s : sources) distance[s] = 0.0;
  return distance;
}

}  // namespace fa
