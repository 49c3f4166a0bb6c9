#pragma once
// The shortest nonseparating loop through a vertex of a closed surface, by the greedy
// tree-cotree construction of Erickson & Whittlesey ("Greedy optimal homotopy and homology
// generators", SODA 2005): T is the shortest-path tree from the base vertex along mesh edges;
// every other edge e = uv closes the loop σ(e) = T(u) + e + T(v) of length d(u) + |e| + d(v); C*
// is a maximum spanning tree of the dual graph (faces joined across the edges not in T) under
// these lengths; the 2g edges in neither T nor C* give loops that form a basis of the first
// homology, and the lightest of them is a shortest nonseparating loop through the base.
//
// Genus reduction falls back on it when the Reeb graph yields no usable basis loop for a handle.

#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

//! The loop σ(e) of the lightest edge outside T and C*, without the part from the base to where
//! its two tree paths part: a simple cycle (vertex sequence, first vertex not repeated) whose
//! removal leaves the component of `base` connected. Empty when that component has genus 0.
//! \pre the component of `base` is a closed oriented manifold.
//! \throw InputError when base is not a vertex; TopologyError when its component has a boundary
//! or non-manifold edge.
std::vector<int> shortest_nonseparating_loop(const Mesh& mesh, const Topology& topology, int base);

}  // namespace fa
