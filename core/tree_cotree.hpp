#pragma once
// The greedy tree-cotree decomposition of Erickson & Whittlesey ("Greedy optimal homotopy and
// homology generators", SODA 2005): T is the shortest-path tree from a root vertex along mesh
// edges; every edge e = uv outside T closes the loop T(u) + e + T(v) of length d(u) + |e| + d(v);
// C* is a maximum spanning tree of the dual graph under these lengths, T's own edges crossed
// last. On a closed surface of genus g, C* avoids T and the 2g edges in neither give loops that
// form a homology basis; with boundary, C* crosses the fewest T edges it needs to stay connected.
// Either way, cutting along every edge C* does not cross leaves the faces glued along a tree.
//
// Serves the shortest nonseparating loop (genus reduction's fallback) and the disk-cut baseline.

#include <vector>

#include "core/mesh.hpp"
#include "core/mesh_paths.hpp"
#include "core/topology.hpp"

namespace fa {

struct TreeCotree {
  EdgePaths tree;                   //!< T: shortest edge paths from the root
  std::vector<char> in_tree;        //!< #E: the edge is in T
  std::vector<double> loop_length;  //!< #E: d(u) + |uv| + d(v) for a reached edge outside T, else -1
  std::vector<char> in_cotree;      //!< #E: C* crosses the edge (interior edges only)
};

//! T and C* of the component of `root`; edges with other than two faces are never crossed.
//! \throw InputError when root is not a vertex.
TreeCotree greedy_tree_cotree(const Mesh& mesh, const Topology& topology, int root);

}  // namespace fa
