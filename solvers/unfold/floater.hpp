#pragma once
// Floater's shape-preserving parameterization (M. S. Floater, "Parametrization and smooth
// approximation of surface triangulations", CAGD 1997): the initial map of every chart.

#include <functional>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh.hpp"

namespace fa {

//! Maps a disk-shaped mesh into the plane. The boundary loop goes onto a circle, spaced by arc
//! length, whose disk has the mesh's surface area (so the map starts near the right scale). Each
//! interior vertex becomes the convex combination of its neighbours with Floater's
//! shape-preserving weights: the one-ring is flattened by the local geodesic polar map (lengths
//! kept, angles scaled to sum to 2π), and the barycentric coordinates of the vertex in every
//! flattened triangle (q_k, q_l, q_l+1) that contains it are averaged over k. Where a scaled angle
//! exceeds kMaxFlattenedAngle (a fold or a needle-sharp cone: the flattened ring does not surround
//! the vertex, and these weights would put it on a ring edge, collapsing a triangle), the vertex
//! gets uniform weights instead (Tutte's). The linear system is solved with Eigen's sparse LU.
//! Every weight is positive, so the result (one UV per vertex, #V, positively oriented) has no
//! flipped triangle and, in exact arithmetic, no degenerate one (Tutte's and Floater's theorem,
//! convex boundary); in floating point, crowding at the far end of a long narrow region can still
//! take triangle areas below rounding.
//! \throw TopologyError if the mesh is not a disk, SolverError if a one-ring is degenerate (zero
//! length edge, no angle) or the solve fails; both name `chart_name`.
std::vector<Vec2> floater_parameterization(const Mesh& mesh, const std::string& chart_name);

//! The linear system of a map by convex combinations (Floater's, Tutte's, mean value): for every
//! vertex with unknown[v] >= 0, uv[v] = Σ w·uv[u] over the (neighbour u, weight w) pairs that
//! `row_weights(v, pairs)` appends, which sum to 1 (a neighbour may come more than once); the other
//! vertices keep their uv. Solved with Eigen's sparse LU. False, with uv unchanged, if a row's
//! weights do not sum to a positive finite number or the solve fails.
bool solve_convex_combinations(std::vector<Vec2>& uv, const std::vector<int>& unknown, int num_unknowns,
                               const std::function<void(int, std::vector<std::pair<int, double>>&)>& row_weights);

//! The largest angle, at a vertex, of a triangle of its flattened one-ring for which Floater's
//! shape-preserving weights are used: π − 1e-4. At a fold the scaled angle is π to rounding
//! (kitten_cracked.off: relative UV area 4e-13), a triangle no optimizer opens again (a collapsed
//! triangle is a stationary point of Green-Lagrange stretch); a sliver of the input itself can
//! come close (cow.off: π − 1.3e-3 at a valence-3 vertex) and keeps its shape-preserving weights.
inline constexpr double kMaxFlattenedAngle = std::numbers::pi - 1e-4;

//! The boundary loop of a disk spread over a circle of `radius` centred at the origin, spaced by
//! the 3D arc length, counter-clockwise. \throw SolverError if the loop has zero length.
std::vector<Vec2> circle_boundary(const Mesh& mesh, const std::vector<int>& loop, double radius,
                                  const std::string& chart_name);

}  // namespace fa
