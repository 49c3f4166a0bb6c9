#pragma once
// Opening the folds that untangle() leaves. untangle() moves one vertex at a time into the kernel
// of its link, which cannot help where a fold's corners all have empty kernels: on kitten x4's
// affine prolongations two neighbouring triangles stayed folded after any number of rounds, and
// the chart fell back to the mean-value start, whose full iterations hold most of that mesh's
// time (bench/README.md, session 13). Here every vertex of a patch around the folds moves at once:
// the patch minimizes the regularized foldover-free energy of Garanzha, Kaporin, Kudryavtseva,
// Protais, Ray & Sokolov ("Foldover-free maps in 50 lines of code", ACM TOG 2021), whose barrier
// det J is replaced by χ(det J, ε) = (det J + √(ε² + det J²)) / 2, finite for folded triangles;
// ε shrinks round after round as the folds open, and the energy tends to the true barrier. The
// patch's outer ring is held, so nothing outside the patch moves.

#include "solvers/unfold/unfolding_domain.hpp"

namespace fa {

struct PatchUntanglingOptions {
  //! Rings of vertices around the folds' corners that move (default 3); when the patch cannot be
  //! untangled with its ring held, it grows to twice as many rings, up to `max_rings`.
  int rings = 8;
  int max_rings = 32;
  //! A patch that would move more vertices than this is not tried (default 5000): each round
  //! costs up to 200 L-BFGS iterations over the patch (kitten x4's 337-vertex patch took 0.7 s).
  int max_vertices = 5000;
  //! Rounds of the ε schedule per patch (default 30), each an L-BFGS minimization of at most 200
  //! iterations.
  int rounds = 30;
  //! Weight θ of the area term against the shape term (default 1/128, as in Garanzha et al.).
  double area_weight = 1.0 / 128.0;
};

//! Moves the movable inner chart vertices (those whose triangles are all chart triangles) near
//! the triangles that are not is_robustly_oriented until every triangle around them is, keeping
//! every other vertex exactly where it is; the reference shape of a triangle is its 3D triangle at
//! the patch's mean scale. Returns whether the domain is then embedded with every triangle robust;
//! otherwise the map is left as it was. Deterministic (one thread).
bool untangle_patches(UnfoldingDomain& domain, const PatchUntanglingOptions& options = {});

}  // namespace fa
