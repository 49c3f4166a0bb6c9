#pragma once
// The topology every chart map needs: a connected, manifold, oriented triangulated disk (filler
// faces included), with its boundary loop and, per interior vertex, the neighbours in cyclic order.

#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

//! Checks that `mesh` is a topological disk (disk_defect of core/topology.hpp) and returns the boundary
//! loop in the orientation of the faces (counter-clockwise once mapped to a positively oriented UV
//! disk). \throw TopologyError naming `chart_name` and the violated condition.
std::vector<int> disk_boundary_loop(const Mesh& mesh, const Topology& topology, const std::string& chart_name);

//! The neighbours of interior vertex v in the counter-clockwise order of its incident faces
//! (each face (v, a, b) gives a before b). \throw TopologyError if the faces around v do not form
//! one closed fan.
std::vector<int> ordered_one_ring(const Mesh& mesh, const Topology& topology, int v, const std::string& chart_name);

}  // namespace fa
