#pragma once
// After the coarse optimum is carried over to a chart (solvers/optimize/coarse_to_fine.hpp), a few
// triangles can hold most of the chart's energy: where untangle() or repair_flips() placed vertices
// anew, or between a coarse boundary edge and the outer boundary. Green-Lagrange grows as σ⁻⁴ on a
// compressed triangle, so such a start is 10–1000 times the optimum although the rest of the chart
// is close to it, and the global Newton steps, bounded by those triangles, take dozens of
// iterations to undo it (kitten_106k's chart 2: its 10 worst of 25k triangles held 52 of an
// energy of 64 after the affine prolongation; the optimum is 0.23). Vertex-local Newton moves on
// those triangles' neighbourhoods alone cost little and undo most of it.

#include "solvers/unfold/unfolding_domain.hpp"
#include "solvers/unfold/unfolding_objective.hpp"

namespace fa {

struct OutlierRelaxationOptions {
  //! Chart triangles whose energy (area × density, the layout measured as the objective measures
  //! it) exceeds this many times the chart's mean are outliers (default 20).
  double factor = 20.0;
  //! Rings of vertices around the outliers' corners that move with them (default 2).
  int rings = 2;
  //! Rounds of vertex-local Newton moves over those vertices, one vertex after another in index
  //! order (default 20; 0 never).
  int rounds = 20;
};

//! Moves the vertices around the outlier triangles by vertex-local Newton steps (each flip-free
//! and lowering the objective); every other vertex stays. Returns how many vertices moved with
//! them (0 when no triangle is an outlier). Deterministic.
int relax_outlier_triangles(UnfoldingDomain& domain, const UnfoldingObjective& objective,
                            const OutlierRelaxationOptions& options);

}  // namespace fa
