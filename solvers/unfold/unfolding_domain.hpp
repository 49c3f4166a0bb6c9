#pragma once
// The planar problem every optimizer works on (paper §4.2): the chart's input triangles, which
// carry stretch, plus scaffold triangles, which cost nothing unless they flip. With the virtual
// square, the scaffold fills the region between the chart's boundary and a square around it (and
// the chart's holes, where segmentation put filler faces), so boundary vertices move as freely as
// interior ones without ever overlapping another part of the chart.

#include <memory>
#include <string>
#include <vector>

#include "core/chart.hpp"
#include "core/topology.hpp"
#include "metrics/stretch_metric.hpp"

namespace fa {

struct ScaffoldOptions {
  bool enabled = true;  //!< false: no virtual square; the chart's boundary stays where it starts
  //! Half side of the virtual square as a multiple of the half extent of the chart's UV bounding
  //! box (default 1.5): room for the boundary to move.
  double square_margin = 1.5;
  //! Vertices on each side of the square besides the corners: boundary vertices / this (default
  //! 8), so that the scaffold triangles are not needlessly thin.
  int boundary_vertices_per_square_vertex = 8;
  //! A filler-only vertex (a free point inside a hole that segmentation filled) of a scaffold
  //! triangle thinner than this (height over its longest edge) leaves the scaffold for good when
  //! it is rebuilt, and its hole is triangulated from its boundary. Where the optimum presses a
  //! hole's sides together such triangles bound every step until the point goes (default 0.03;
  //! 1e-3 before session 6: bench/README.md, "What bounds the steps on dragon_100k's largest
  //! chart").
  double trapped_filler_thinness = 0.03;
};

//! The size at which a chart's stretch is measured and optimized.
enum class UnfoldingScale {
  //! The UV layout as it is (eq. 12). Green-Lagrange then has its own optimum size — larger than
  //! the 3D area, as it punishes undersampling more — which the atlas's one ρ undoes anyway.
  Absolute,
  //! After a uniform scale that makes the chart's UV area its 3D area: ρ of eq. 16-17 per chart,
  //! so that what is minimized is what the atlas reports (its ρ is then 1 too).
  SurfaceArea,
};

struct UnfoldingDomain {
  std::string chart_name;
  //! UV of every vertex: the chart's vertices [0, num_chart_vertices), then the square's.
  std::vector<Vec2> uv;
  int num_chart_vertices = 0;
  //! Triangles [0, num_chart_triangles) are the chart's input faces (stretch), the rest scaffold.
  std::vector<Face> triangles;
  int num_chart_triangles = 0;
  std::vector<Vec3> positions;           //!< #num_chart_vertices: the chart's 3D vertices
  std::vector<SurfaceTriangle> surface;  //!< #chart triangles: the 3D triangle in its plane
  double surface_area = 0.0;             //!< Σ of their 3D areas
  //! Metrics that need the global scale are always measured at SurfaceArea.
  UnfoldingScale scale = UnfoldingScale::SurfaceArea;
  std::vector<char> movable;             //!< #uv
  ScaffoldOptions scaffold;
  //! With the scaffold: the boundary edges of the input faces (outer boundary and holes), which
  //! the scaffold triangulation must keep, and the vertices only filler faces use.
  std::vector<std::array<int, 2>> constraint_edges;
  std::vector<int> filler_only_vertices;
  //! The chart's outer boundary loop (its faces, filler included, form a disk), in the faces'
  //! orientation; empty if the chart is not a disk.
  std::vector<int> outer_boundary;
  int num_square_vertices = 0;

  // Derived connectivity, refreshed by update_connectivity() after the triangles change.
  Csr vertex_triangles;  //!< #uv rows: the triangles using each vertex
  //! Vertices grouped so that no two in a group share a triangle (greedy colouring in index
  //! order, deterministic); only movable vertices appear.
  std::vector<std::vector<int>> colour_classes;

  bool is_chart_triangle(int t) const { return t < num_chart_triangles; }
  void update_connectivity();
};

//! The problem for `chart` starting from `initial_uv` (#V of chart.mesh). Without the scaffold,
//! the vertices on the chart's boundary are fixed and the filler faces are the only scaffold.
//! \throw SolverError naming the chart if the initial map flips a triangle or the scaffold cannot
//! be built.
UnfoldingDomain make_unfolding_domain(const Chart& chart, const std::vector<Vec2>& initial_uv,
                                      const ScaffoldOptions& options, const std::string& chart_name);

//! Rebuilds the scaffold for the current UVs (no-op without the scaffold) and refreshes the
//! connectivity. Called after each sweep so that the scaffold never pins the boundary. A
//! filler-only vertex of a scaffold triangle thinner than scaffold.trapped_filler_thinness leaves
//! filler_only_vertices for good: the hole it was in is triangulated from its boundary.
void retriangulate_scaffold(UnfoldingDomain& domain);

//! The orientation test of every optimizer: counter-clockwise by CGAL's exact (filtered)
//! orientation predicate. A sign computed in plain double precision can be wrong for a
//! near-degenerate triangle, and the scaffold's triangulation, which uses the exact predicates,
//! would then see the boundary cross itself.
bool is_well_oriented(const UVTriangle& uv);

//! is_well_oriented, and not so thin that rounding its corners (a uniform scale, the packer's
//! placement) can flip it: its height over its longest edge at least 1e-12 of the larger of that
//! edge and its coordinates' magnitude.
bool is_robustly_oriented(const UVTriangle& uv);

//! Triangle t of the domain at its current UVs.
UVTriangle uv_triangle(const UnfoldingDomain& domain, int t);

//! True when every triangle (chart or scaffold) is_well_oriented and all UVs are finite.
bool domain_is_embedded(const UnfoldingDomain& domain);

}  // namespace fa
