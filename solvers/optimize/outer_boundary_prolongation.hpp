#pragma once
// The fine chart's outer boundary between the coarse level's boundary vertices, for prolong()
// (coarse_to_fine.hpp). The coarse optimum fixes the sampled vertices; the others follow the
// centripetal Catmull-Rom curve through them, spaced by 3D arc length, and the ears are shaped
// (shape_ears).
//
// Why the curve can need damping: the coarse optimum presses parts of its boundary together
// wherever the surface's outline has a narrow notch or spike (the scaffold's contact rule lets
// them close to a fraction of their gap), and a curve that bends with the coarse polygon then
// reaches across to the other side. The boundary crosses itself, no scaffold can be built, and
// both prolongations fail: kitten x16's 298k-triangle chart crossed in one notch and started from
// Floater's map (89 full iterations instead of 5). The coarse polygon itself is simple, so
// bending less near the crossings always ends it.

#include <vector>

#include "solvers/unfold/unfolding_domain.hpp"

namespace fa {

//! Places the outer boundary's vertices that are not `fixed` (#num_chart_vertices; the coarse
//! level's vertices, already at the coarse optimum) as above and marks them fixed. With
//! `max_halvings` > 0, where the boundary then crosses itself, each stretch between two fixed
//! vertices that holds a crossing edge halves its curve's offset from the straight chord, round
//! after round until the boundary is simple (after `max_halvings` halvings a stretch is its chord);
//! the ears are shaped anew each round. Where nothing crosses, the result is the full curve.
//! Returns false if no boundary vertex is fixed or, with `max_halvings` > 0, the boundary still
//! crosses itself (it is then left as in the last round); with 0 the boundary is not checked (the
//! scaffold's triangulation finds a crossing). Deterministic; O(m log m) per round for m boundary
//! vertices.
bool place_outer_boundary(UnfoldingDomain& fine, std::vector<char>& fixed, int max_halvings);

}  // namespace fa
