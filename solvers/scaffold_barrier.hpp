#pragma once
// The small barrier the global optimizers put on scaffold triangles (after Jiang et al. 2017's
// scaffold framework): symmetric Dirichlet of each scaffold triangle measured against its shape
// where an iteration starts, weighted by that shape's area. At its minimum where the iteration
// starts, it leaves the step's target alone, but it keeps the step from squeezing scaffold
// triangles: without it, a boundary that presses against the scaffold stops every other vertex,
// because every step would flip a scaffold triangle.

#include <vector>

#include "metrics/stretch_metric.hpp"
#include "solvers/unfolding_domain.hpp"

namespace fa {

//! The scaffold triangles' current shapes (the plane's own coordinates serve as the "surface"
//! of each), in the order of domain.triangles after the chart's.
std::vector<SurfaceTriangle> scaffold_rest_shapes(const UnfoldingDomain& domain);

//! Σ rest area · symmetric Dirichlet of the scaffold triangles at the current UVs, summed in a
//! fixed order; +inf if one is degenerate or flipped. With `gradient` (2 per domain vertex), adds
//! `weight` times the barrier's gradient to it.
double scaffold_barrier(const UnfoldingDomain& domain, const std::vector<SurfaceTriangle>& rest,
                        std::vector<double>* gradient = nullptr, double weight = 1.0);

}  // namespace fa
