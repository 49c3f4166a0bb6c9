#pragma once
// AGD of the pieces that genus reduction and feature identification cut from one closed surface,
// without new geodesic solves. AGD is a quadrature over K sample sources, each standing for the
// area of its geodesic Voronoi cell (core/agd.hpp). Away from a cut, the geodesic distance between
// two points of a piece is the same on the piece as on the whole surface, so the AGD of a piece is
// the same sum restricted to the cells that meet the piece, each weighted by the area of its part
// inside the piece: once the K distance fields of the whole surface are stored, every piece costs
// K multiply-adds per vertex instead of K fast marches. Vertices the cuts and fillings created
// (no input vertex) take the harmonic interpolation of the values around them, as the fillers are
// smooth caps over the holes; their area counts for the cell of the nearest input vertex.
// With a ProxyGeodesicSolver the K fields are kept on the proxy's vertices and interpolated at each
// sampled vertex from its carrier triangle, so the memory is K floats per proxy vertex.

#include <vector>

#include "core/agd.hpp"
#include "core/chart.hpp"
#include "core/geodesic_solver.hpp"
#include "core/progress.hpp"
#include "core/proxy_geodesics.hpp"

namespace fa {

class PieceAgd {
 public:
  //! Samples `surface` (one closed or open connected surface; its face_source and vertex_source
  //! name the input faces and vertices that later pieces refer to) as average_geodesic_distance
  //! does: options.sources farthest-point samples from the vertex options.start names, every
  //! vertex when 0 or more than #V. Stores the
  //! K x #V distances as floats (4 K bytes per vertex; per proxy vertex when `solver` is a
  //! ProxyGeodesicSolver). `solver` is built for surface.mesh.
  //! \throw ConfigError for n not in {0, 1, 2}, sources < 0, or more than 2^28 stored distances;
  //! InputError for a surface without faces.
  PieceAgd(const TrackedMesh& surface, const GeodesicSolver& solver, const AgdOptions& options,
           const Progress& progress = {});

  //! AGD_n of `piece` (#V of piece.mesh), normalized so that its minimum is 1: a surface made from
  //! the sampled one by cuts and fillings, whose face_source and vertex_source name the same input
  //! faces and vertices. A vertex of an input face is the copy in that face of the sampled surface
  //! (so the two sides of a cut keep their own distances). Empty when the piece has no input face
  //! of the sampled surface, or when fewer than `min_cells` sample cells meet it (too coarse a
  //! quadrature: the caller then samples the piece itself).
  std::vector<double> piece_agd(const TrackedMesh& piece, int min_cells = 1) const;

  //! Whether each vertex of `piece` may be a feature tip: with a proxy only the proxy's own
  //! vertices, as AGD carried into a proxy triangle is a convex function of the position there
  //! (a sum of squares of linear ones) whose maxima are its corners, and the other maxima the fine
  //! mesh shows are where neighbouring vertices were carried onto different triangles. Every
  //! vertex without a proxy.
  std::vector<char> tip_candidates(const TrackedMesh& piece) const;

  //! How many sample cells meet `piece` (cells of the vertices of its input faces): the
  //! quadrature's resolution.
  int cells_on(const TrackedMesh& piece) const;

  int num_samples() const { return num_samples_; }

 private:
  //! AGD over `mesh` whose vertex v is the sampled-surface vertex base[v] (-1: interpolated).
  std::vector<double> evaluate(const Mesh& mesh, const std::vector<int>& base) const;
  //! For every vertex of `piece`, the sampled-surface vertex it copies, or -1.
  std::vector<int> base_vertices(const TrackedMesh& piece) const;
  //! How many sample cells the sampled vertices `base` meet.
  int cells_met(const std::vector<int>& base) const;

  int exponent_ = 2;
  int num_samples_ = 0;
  std::vector<Face> surface_faces_;  //!< faces of the sampled surface
  std::vector<int> base_face_of_input_;  //!< input face -> the sampled-surface face, or -1
  std::vector<int> base_vertex_source_;  //!< vertex_source of the sampled surface
  std::vector<int> cell_;           //!< sampled-surface vertex -> its sample cell, -1 if unreachable
  //! [v * K + k]: distance from sample k to sampled vertex v, or to proxy vertex v with a proxy
  std::vector<float> distances_;
  std::vector<ProxyCarrier> carriers_;  //!< sampled vertex -> proxy triangle; empty without a proxy
  std::vector<char> proxy_vertex_;      //!< sampled vertex is a vertex of the proxy; empty without one
};

}  // namespace fa
