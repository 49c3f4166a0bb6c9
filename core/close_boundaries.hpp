#pragma once
// Closing every hole of an open surface with flagged filler, so that the topological analysis
// (Reeb graph, genus reduction, feature identification) always runs on closed surfaces.

#include <vector>

#include "core/chart.hpp"
#include "core/hole_filling.hpp"

namespace fa {

//! Fills every boundary loop of `mesh` with fill_hole(). Returns one entry per loop, in the order
//! of boundary_loops(). \throw TopologyError when the boundary touches itself at a vertex (a
//! non-manifold vertex: no filling of it is a manifold disk per loop) or a loop cannot be filled.
std::vector<FilledHole> close_boundaries(TrackedMesh& mesh, const HoleFillingOptions& options = {});
//! The same with `loops` = boundary_loops(mesh.mesh, build_topology(mesh.mesh)), for callers that
//! know them (cut_side_boundary_loops).
std::vector<FilledHole> close_boundaries(TrackedMesh& mesh, const std::vector<std::vector<int>>& loops,
                                         const HoleFillingOptions& options = {});

}  // namespace fa
