#pragma once
// As-rigid-as-possible parameterization (Liu, Zhang, Xu, Gotsman & Gortler, "A local/global
// approach to mesh parameterization", SGP 2008): a starting map for the unfolding that is close
// to isometric, with a free boundary.
//
// Why: Floater's map puts the boundary on a circle and compresses the triangles near it by orders
// of magnitude; LSCM keeps angles but not areas. From either, projected Newton on Green-Lagrange
// spends most of its iterations on steps cut short by triangles about to flip while the areas are
// redistributed. ARAP's energy Σ A_t ‖J_t − R_t‖² already asks for the areas and the angles of
// the surface, so its minimizer is near Green-Lagrange's.

#include <span>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

struct ArapOptions {
  //! Local/global iterations (default 10; 0 returns the start). From LSCM on kitten_106k's large
  //! charts, 30 instead of 10 did not save projected Newton any iteration (37/28/20 after 30,
  //! 34/22/19 after 10).
  int iterations = 10;
};

//! ARAP from `uv` (#V of mesh, e.g. LSCM's map), every face weighted by its 3D area: the local
//! step gives each triangle the rotation closest to its Jacobian, the global step solves the
//! Poisson system (the cotangent Laplacian, factored once, one vertex pinned) for the map whose
//! Jacobians are nearest those rotations. Deterministic. ARAP is not guaranteed to be an
//! embedding: it folds around cone points the surface cannot flatten (needle-sharp vertices) and
//! where the start is strongly compressed, and its free boundary can cross itself; callers check
//! the result (check_embedding).
//! \throw SolverError naming `chart_name` if the system cannot be solved.
//! With `pinned` (#V, nonzero: the vertex keeps its UV; empty: the first vertex of the first face
//! is pinned), the global step solves for the other vertices only: a fixed boundary that ARAP
//! cannot make cross itself.
std::vector<Vec2> arap_parameterization(const Mesh& mesh, std::vector<Vec2> uv, const ArapOptions& options,
                                        const std::string& chart_name, std::span<const char> pinned = {});

}  // namespace fa
