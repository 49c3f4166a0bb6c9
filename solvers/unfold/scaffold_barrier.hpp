#pragma once
// The small barrier the global optimizers put on scaffold triangles (after Jiang et al. 2017's
// scaffold framework): symmetric Dirichlet of each scaffold triangle measured against its shape
// where an iteration starts, weighted by that shape's area. At its minimum where the iteration
// starts, it leaves the step's target alone, but it keeps the step from squeezing scaffold
// triangles: without it, a boundary that presses against the scaffold stops every other vertex,
// because every step would flip a scaffold triangle.

#include <vector>

#include "metrics/stretch_metric.hpp"
#include "solvers/unfold/unfolding_domain.hpp"

namespace fa {

//! The scaffold triangles' current shapes (the plane's own coordinates serve as the "surface"
//! of each), in the order of domain.triangles after the chart's.
std::vector<SurfaceTriangle> scaffold_rest_shapes(const UnfoldingDomain& domain);

//! The barrier's weight per unit of scaffold area for a chart of energy `chart_energy`:
//! `relative_weight` times the chart's energy per unit of 3D area, so the barrier keeps the same
//! share of the objective whatever the chart's stretch.
double scaffold_barrier_weight(double relative_weight, double chart_energy, const UnfoldingDomain& domain);

//! weight · Σ rest area · symmetric Dirichlet of the scaffold triangles at the current UVs,
//! summed in a fixed order; +inf if one is degenerate or flipped. With `gradient` (2 per domain
//! vertex), adds the weighted barrier's gradient to it. At the rest shapes it is
//! scaffold_barrier_at_rest, its minimum.
double scaffold_barrier(const UnfoldingDomain& domain, const std::vector<SurfaceTriangle>& rest, double weight,
                        std::vector<double>* gradient = nullptr);

//! The barrier at the rest shapes themselves: weight · 4 · Σ rest area (without evaluating them).
double scaffold_barrier_at_rest(const std::vector<SurfaceTriangle>& rest, double weight);

}  // namespace fa
