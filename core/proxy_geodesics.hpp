#pragma once
// Geodesic distances of a large surface from a decimated proxy (core/decimated_proxy.hpp): each
// query marches on the proxy from the proxy vertices that stand for the sources and interpolates
// the result at every fine vertex from its carrier triangle. AGD, farthest-point sampling and the
// distance fields that PieceAgd keeps are global, smooth quantities; the proxy's distances are off
// by less than one proxy edge (the source moved to a proxy vertex; on a sphere under 1 % of the half
// circumference on average, tests/decimated_proxy_test.cpp), while one march costs
// O(#proxy F log #proxy F) + O(#V) instead of O(#V log #V). Everything that cuts or grows regions
// still works on the fine mesh.

#include <memory>
#include <span>
#include <vector>

#include "core/decimated_proxy.hpp"
#include "core/geodesic_solver.hpp"

namespace fa {

struct ProxyGeodesicsOptions {
  //! Surfaces with at least this many faces get their distances from a proxy; smaller ones from
  //! the surface itself. 0 never uses a proxy. Not in the paper: above the paper's models (20k).
  int min_faces = 200000;
  //! Faces of the proxy: the resolution of the distance fields.
  int faces = 50000;
};

//! \throw ConfigError for min_faces < 0 or faces < 1000.
void check_proxy_geodesics_options(const ProxyGeodesicsOptions& options);

class ProxyGeodesicSolver : public GeodesicSolver {
 public:
  //! Decimates `mesh` (an oriented manifold) to options.faces faces and builds `backend`'s solver
  //! on the proxy. \throw InputError as decimate_proxy.
  ProxyGeodesicSolver(const Mesh& mesh, const ProxyGeodesicsOptions& options, GeodesicBackend backend);
  //! The same where the mesh's connectivity is built already.
  ProxyGeodesicSolver(const Mesh& mesh, const Topology& topology, const ProxyGeodesicsOptions& options,
                      GeodesicBackend backend);

  //! The interpolated proxy distances (#V of the fine mesh), 0 at the sources themselves.
  std::vector<double> distances(std::span<const int> sources) const override;
  int num_vertices() const override { return static_cast<int>(isolated_.size()); }

  //! Distances on the proxy's vertices from the proxy vertices standing for the fine `sources`.
  std::vector<double> proxy_distances(std::span<const int> sources) const;
  const DecimatedProxy& proxy() const { return proxy_; }

 private:
  DecimatedProxy proxy_;
  std::unique_ptr<GeodesicSolver> coarse_;
  std::vector<char> isolated_;  //!< #V of the fine mesh
};

//! The solver AGD runs on: a ProxyGeodesicSolver when `mesh` has at least proxy.min_faces faces
//! (and proxy.min_faces > 0) and is an oriented manifold, else make_geodesic_solver(mesh, backend).
std::unique_ptr<GeodesicSolver> make_distance_field_solver(const Mesh& mesh, GeodesicBackend backend,
                                                           const ProxyGeodesicsOptions& proxy);

}  // namespace fa
