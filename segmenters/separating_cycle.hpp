#pragma once
// From a separating region R to the separating cycle of a feature (paper §3.3, steps 1-3, Fig. 7):
// R is collapsed to its skeleton, the loops that cannot separate the tip's feature are dropped, and
// the remaining cycle is shortened and smoothed.

#include <array>
#include <span>
#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

//! Step 1. R (the faces listed) as a 2-complex, reduced by elementary collapses: a triangle with a
//! free edge (an edge of no other triangle of the complex) is removed together with that edge; of
//! all possible collapses the one through the edge of largest AGD (mean of its two ends) goes first,
//! ties by edge index. Then dangling edges (a vertex of degree 1) are collapsed from the remaining
//! 1-complex. Returns the edge indices (of `topology`) that are left, sorted: a graph in which every
//! vertex has degree >= 2. Triangles that can never be collapsed (R covers a closed surface) are
//! dropped with their edges — they bound no loop.
std::vector<int> collapse_to_skeleton(const Topology& topology, std::span<const int> region_faces,
                                      const std::vector<double>& vertex_agd);

//! The skeleton as loops (vertex cycles, the first vertex not repeated). A component in which
//! every vertex has degree 2 is one loop; a component with branch vertices gives the fundamental
//! cycles of its BFS spanning tree (one per edge outside the tree).
std::vector<std::vector<int>> skeleton_loops(const Topology& topology, std::span<const int> skeleton_edges);

//! Faces reachable from `seed_face` by crossing edges not marked in `blocked` (#E), sorted.
std::vector<int> grow_faces(const Topology& topology, int seed_face, const std::vector<char>& blocked);

//! Step 2. The loops of the skeleton that bound the region grown from the tip: the boundary loops
//! of the faces reachable from `tip` without crossing a skeleton edge (loops outside the feature are
//! unreachable and never appear). Of these, the loop of lowest mean AGD is the separating cycle rho
//! (the others lie inside the feature, nearer the tip). Empty when none is found (the skeleton does
//! not separate the tip). `inner_loops` receives how many reachable loops were dropped.
std::vector<int> choose_separating_cycle(const Mesh& mesh, const Topology& topology, int tip,
                                         std::span<const int> skeleton_edges,
                                         const std::vector<double>& vertex_agd, int* inner_loops = nullptr);

}  // namespace fa
