#pragma once
// Contact between parts of a chart's boundary in the plane. Where a part of the boundary presses
// onto another (the sides of a crack the optimum wants shut, a protrusion pressed onto its
// neighbour), a scaffold triangle between them flattens, and the first step that would flip it
// bounds the whole step: the optimizer stalls with the parts still sliding past each other. The
// step is therefore changed so that every such contact closes by at most a fraction of its gap per
// unit step, while the motion along the contact (sliding) stays free.

#include <functional>
#include <vector>

#include "solvers/unfold/unfolding_domain.hpp"

namespace fa {

struct ContactOptions {
  //! A scaffold triangle whose corners are all on the chart's boundary is a contact when its
  //! height over its longest edge is below this (default 0.01).
  double max_thinness = 0.01;
  //! A contact may close by at most this fraction of its gap along a unit step (default 0.5).
  double max_closing = 0.5;
};

//! Removes from `direction` (2 per domain vertex) the part of every contact's closing motion that
//! goes beyond options.max_closing of its gap: each contact's corners get the smallest change
//! (least squares) that brings the closing speed down to that bound, in a few Gauss-Seidel passes
//! in a fixed order (deterministic). Returns the number of contacts changed.
int limit_contact_closing(const UnfoldingDomain& domain, const ContactOptions& options,
                          std::vector<double>& direction);

//! A step went `t` along `direction` and stopped at `flip_limit`, `kernel_fraction` of the way to
//! the first triangle that would flip. When that triangle is a scaffold triangle, it is often a
//! sliver the triangulation put between two parts of the boundary that slide along each other or
//! across a hole; rebuilt where the step stopped, the scaffold no longer has it. So while a
//! scaffold triangle stops each piece and the rebuilt scaffold no longer has it, the step goes on
//! along the same direction, up to the Newton step's length (1) and at most `max_slides` pieces.
//! `search(limit)` is the line search of one piece from the current map, at most `limit` along the
//! direction; it returns how far it went (0: not at all). A triangle still there after the rebuild
//! joins parts of the boundary that truly approach each other (limit_contact_closing) and ends the
//! step, as does a triangle with a free filler vertex, which is no sliver: left that close to an
//! edge, the rebuild would drop it from its hole for good (retriangulate_scaffold). Returns the
//! number of pieces searched.
int slide_through_scaffold(UnfoldingDomain& domain, const std::vector<double>& direction, double t,
                           double flip_limit, int max_slides, double kernel_fraction,
                           const std::function<double(double)>& search);

}  // namespace fa
