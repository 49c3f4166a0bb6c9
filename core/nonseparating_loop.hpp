#pragma once
// The shortest nonseparating loop through a vertex of a closed surface: of the 2g edges in
// neither T nor C* of the greedy tree-cotree rooted there (core/tree_cotree.hpp), the one closing
// the shortest loop gives it (Erickson & Whittlesey, SODA 2005).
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
