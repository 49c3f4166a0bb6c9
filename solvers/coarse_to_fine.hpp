#pragma once
// Coarse-to-fine unfolding (the paper's future work, §7): a large chart is first unfolded on a
// coarse triangulation of its own surface, and the result, carried over to every vertex, is
// where the optimization of the full chart starts.
//
// Why: from Floater's map, whose triangles near the boundary are strongly compressed, a Newton
// method on Green-Lagrange spends most of its iterations bounded by the first chart triangle that
// would flip, and their number grows with the resolution (30 at 10k faces, over 100 at 100k on
// the bench chart). On a coarse level those iterations are cheap; from the carried-over map the
// full chart needs only a few.
//
// The coarse level is built in the plane of the initial map, which must have a convex outer
// boundary (Floater's circle; otherwise there is no coarse level): vertices sampled evenly on the
// 3D surface (every vertex at least a radius from the ones taken before it, the outer boundary's
// vertices first), their Delaunay triangulation in the initial map's plane, and those triangles
// lifted to the sampled vertices' 3D positions. The restriction of the initial map is then a
// flip-free map of the coarse level, as the triangulation is one of that very plane. Every fine
// vertex keeps its barycentric coordinates in the coarse triangle it lies in (or, just outside
// the coarse boundary, the nearest one's), which carry the coarse optimum over to it. The
// segmentation's filler faces are coarsened with the rest: on the coarse level they carry stretch
// like the chart's own faces, which changes only where the fine optimization starts.

#include <array>
#include <optional>
#include <vector>

#include "solvers/unfolding_domain.hpp"

namespace fa {

struct CoarseToFineOptions {
  //! Charts with at least this many triangles are first unfolded on a coarse level (default
  //! 4000; 0 never). Below it a chart's iterations cost a few milliseconds each.
  int min_triangles = 4000;
  //! About this many vertices of the chart per vertex of the coarse level (default 10).
  double coarsening = 10.0;
  //! Sweeps of vertex-local Newton moves (solvers/parallel_newton.hpp) on the full chart right
  //! after the coarse map is carried over (default 4): they cost a few global iterations' time
  //! in all and remove most of what the coarse level cannot represent, the strain of fine
  //! triangles that straddle coarse edges, which would otherwise take the global iterations
  //! many steps that each halve it.
  int local_sweeps = 4;
};

struct CoarseLevel {
  UnfoldingDomain domain;  //!< the coarse problem, starting from the restriction of the initial map
  //! Per vertex of the fine chart: three coarse vertices and their weights (summing to 1).
  std::vector<std::array<int, 3>> corners;
  std::vector<std::array<double, 3>> weights;
};

//! The coarse level of `fine` at its current UVs, or nothing when the chart is below
//! options.min_triangles, its outer boundary is not convex in the current map, or the coarse
//! level would not be much smaller.
std::optional<CoarseLevel> make_coarse_level(const UnfoldingDomain& fine, const CoarseToFineOptions& options);

//! Moves the fine chart's vertices to where the coarse level's current map puts them. A fine
//! triangle that straddles coarse edges can come out flipped where the coarse map bends sharply
//! (near strongly compressed parts of the initial map); the vertices of flipped triangles, and
//! then their neighbours, are moved to the mean of their neighbours, up to `smoothing_rounds`
//! times. Returns whether every chart triangle is then well oriented (the scaffold is not
//! rebuilt).
bool prolong(const CoarseLevel& coarse, UnfoldingDomain& fine, int smoothing_rounds = 10);

}  // namespace fa
