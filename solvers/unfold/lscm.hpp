#pragma once
// Least squares conformal maps (Lévy, Petitjean, Ray & Maillot 2002): the free-boundary initial
// map. Two boundary vertices are pinned; the discrete Cauchy-Riemann equations ∇v = ∇u rotated
// by 90° are solved in the least-squares sense, each triangle weighted by its area.

#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! One UV per vertex (#V), scaled so that the UV area equals the surface area and centred on the
//! origin. The pins are two boundary vertices far apart in 3D (a double farthest-point sweep).
//! LSCM does not guarantee an embedding: callers check for flips and overlaps.
//! \throw TopologyError if the mesh is not a disk, SolverError if the solve fails (both naming
//! `chart_name`).
std::vector<Vec2> lscm_parameterization(const Mesh& mesh, const std::string& chart_name);

}  // namespace fa
