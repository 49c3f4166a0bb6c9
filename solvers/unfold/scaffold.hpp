#pragma once
// Scaffold triangles (paper §4.2): a virtual square around the chart in the UV plane and a
// constrained Delaunay triangulation (CGAL) of the region between the chart's boundary and the
// square, and of the chart's holes (where segmentation's filler faces were; their vertices stay
// as free points until the triangles around one collapse: retriangulate_scaffold). Rebuilding it
// from the current UVs after every sweep gives the best-shaped scaffold (Delaunay maximizes the
// smallest angle, which is what the paper's aspect-ratio edge flips converge to), so it never pins
// the boundary.

#include <vector>

#include "solvers/unfold/unfolding_domain.hpp"

namespace fa {

//! Puts the square's vertices (domain.uv[num_chart_vertices..]) evenly on a square centred on the
//! chart's UV bounding box, with half side square_margin × the box's larger half extent.
void place_virtual_square(UnfoldingDomain& domain);

//! The scaffold triangles, counter-clockwise, for the current UVs: the faces of the constrained
//! Delaunay triangulation of the square, the constraint edges and the filler-only vertices that
//! lie outside the chart's input faces (odd nesting depth across constraints).
//! \throw SolverError naming the chart if the chart's boundary crosses itself or two vertices
//! coincide.
std::vector<Face> triangulate_scaffold(const UnfoldingDomain& domain);

}  // namespace fa
