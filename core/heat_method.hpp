#pragma once
// Geodesic distances by the heat method (Crane, Weischedel & Wardetzky 2013, "Geodesics in
// Heat"): integrate heat flow from the sources for a short time t, normalize its gradient to a
// unit field X pointing away from the sources, and recover the distance as the function whose
// gradient best matches X (a Poisson problem). Both sparse systems are factored once per mesh
// (Eigen SimplicialLDLT), so each source costs a few back-substitutions.
//
// Boundaries: the heat step is solved with Neumann and with Dirichlet (u = 0) conditions and the
// two solutions are averaged, as the paper recommends (§3.2.2); the Poisson step uses the natural
// (Neumann) condition. Several components: each one is solved independently through the
// block structure of the matrices; a component without a source is unreachable.
// Limitation: the heat decays like exp(-d / sqrt(t)); beyond about 700 sqrt(t) = 700 h from the
// sources it underflows and the normalized gradient is undefined there (such vertices get the
// value of a zero field). Meshes of up to ~10^6 faces and normal shapes stay well within this.

#include <memory>
#include <span>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/geodesic_solver.hpp"
#include "core/mesh.hpp"

namespace fa {

struct HeatMethodOptions {
  //! t = time_factor * h^2 with h the mean edge length. Crane et al. choose 1; here 4 is the
  //! default because the single backward-Euler heat step decays like exp(-d / sqrt(t)): at t = h^2
  //! it falls below double precision some 40 edges from the source, and on meshes with obtuse
  //! triangles (the bunny) the normalized gradient there is noise — whole distance fields came out
  //! inverted. At 4 h^2 the bunny's fields are within 3 % mean error of fast marching.
  double time_factor = 4.0;
};

class HeatMethodSolver : public GeodesicSolver {
 public:
  //! Builds the cotan Laplacian L and the lumped mass matrix M (one third of the incident face
  //! areas) and factors M + tL (Neumann, and Dirichlet when there is a boundary) and L (shifted by
  //! a negligible multiple of M so it is definite). \throw SolverError if a factorization fails.
  explicit HeatMethodSolver(const Mesh& mesh, const HeatMethodOptions& options = {});
  ~HeatMethodSolver() override;

  std::vector<double> distances(std::span<const int> sources) const override;
  int num_vertices() const override { return static_cast<int>(mass_.size()); }
  double time_step() const { return time_step_; }

 private:
  using Factorization = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;

  std::vector<Vec3> positions_;
  std::vector<Face> faces_;
  std::vector<double> mass_;          //!< #V lumped vertex areas
  std::vector<char> isolated_;        //!< #V
  std::vector<char> on_boundary_;     //!< #V
  std::vector<int> vertex_component_;  //!< #V, -1 for isolated vertices
  std::vector<double> component_mass_;
  double time_step_ = 0.0;
  std::unique_ptr<Factorization> heat_neumann_;
  std::unique_ptr<Factorization> heat_dirichlet_;  //!< null on closed meshes
  std::unique_ptr<Factorization> poisson_;
};

}  // namespace fa
