#pragma once
// Counting the defects that make a triangle mesh something other than an oriented 2-manifold
// (with or without boundary). Algorithms that walk around vertices (Reeb graph, cutting) check
// this first so that bad input gives a clear error instead of a wrong answer.

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

struct ManifoldDefects {
  int non_manifold_edges = 0;      //!< edges with more than two faces
  int non_manifold_vertices = 0;   //!< vertices whose faces form more than one fan
  int misoriented_edges = 0;       //!< two-face edges traversed in the same direction by both faces
  int degenerate_faces = 0;        //!< faces that repeat a vertex index
  int boundary_edges = 0;          //!< edges with exactly one face
  int first_bad_vertex = -1;       //!< a vertex at a defect (any of the first four kinds), -1 if none

  bool oriented_manifold() const {
    return non_manifold_edges == 0 && non_manifold_vertices == 0 && misoriented_edges == 0 && degenerate_faces == 0;
  }
  bool closed_oriented_manifold() const { return oriented_manifold() && boundary_edges == 0; }
};

//! Counts the defects of `mesh` (unreferenced vertices are ignored). O(F).
ManifoldDefects find_manifold_defects(const Mesh& mesh, const Topology& topology);

}  // namespace fa
