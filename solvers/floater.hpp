#pragma once
// Floater's shape-preserving parameterization (M. S. Floater, "Parametrization and smooth
// approximation of surface triangulations", CAGD 1997): the initial map of every chart.

#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! Maps a disk-shaped mesh into the plane. The boundary loop goes onto a circle, spaced by arc
//! length, whose disk has the mesh's surface area (so the map starts near the right scale). Each
//! interior vertex becomes the convex combination of its neighbours with Floater's
//! shape-preserving weights: the one-ring is flattened by the local geodesic polar map (lengths
//! kept, angles scaled to sum to 2π), and the barycentric coordinates of the vertex in every
//! flattened triangle (q_k, q_l, q_l+1) that contains it are averaged over k. The linear system is
//! solved with Eigen's sparse LU. The result is one UV per vertex (#V), positively oriented, and
//! without flips (Tutte's theorem, convex boundary).
//! \throw TopologyError if the mesh is not a disk, SolverError if a one-ring is degenerate (zero
//! length edge, no flattened triangle containing the vertex) or the solve fails; both name
//! `chart_name`.
std::vector<Vec2> floater_parameterization(const Mesh& mesh, const std::string& chart_name);

//! The boundary loop of a disk spread over a circle of `radius` centred at the origin, spaced by
//! the 3D arc length, counter-clockwise. \throw SolverError if the loop has zero length.
std::vector<Vec2> circle_boundary(const Mesh& mesh, const std::vector<int>& loop, double radius,
                                  const std::string& chart_name);

}  // namespace fa
