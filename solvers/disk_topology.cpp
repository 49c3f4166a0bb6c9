#include "solvers/disk_topology.hpp"

#include <unordered_map>

#include "core/errors.hpp"

namespace fa {

std::vector<int> disk_boundary_loop(const Mesh& mesh, const Topology& topology, const std::string& chart_name) {
  const std::string where = "chart '" + chart_name + "'";
  if (mesh.num_faces() == 0) throw TopologyError(where + " has no faces");
  for (int e = 0; e < topology.num_edges(); ++e)
    if (!topology.is_manifold_edge(e))
      throw TopologyError(where + " is not a disk: edge " + std::to_string(topology.edges[e][0]) + "-" +
                          std::to_string(topology.edges[e][1]) + " is non-manifold");
  // Two faces sharing an edge must traverse it in opposite directions.
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = topology.face_neighbors[f][k];
      if (g < 0) continue;
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      for (int j = 0; j < 3; ++j)
        if (mesh.faces[g][j] == a && mesh.faces[g][(j + 1) % 3] == b)
          throw TopologyError(where + " is not orientable as given: faces " + std::to_string(f) + " and " +
                              std::to_string(g) + " traverse an edge in the same direction");
    }
  if (connected_components(mesh).count != 1) throw TopologyError(where + " is not a disk: it is not connected");
  const int chi = euler_characteristic(mesh);
  const std::vector<std::vector<int>> loops = boundary_loops(mesh, topology);
  if (chi != 1 || loops.size() != 1)
    throw TopologyError(where + " is not a disk: Euler characteristic " + std::to_string(chi) + ", " +
                        std::to_string(loops.size()) + " boundary loops (a disk has 1 and 1)");
  std::vector<char> seen(mesh.num_vertices(), 0);
  for (int v : loops[0]) {
    if (seen[v]) throw TopologyError(where + " is not a disk: its boundary touches itself at vertex " + std::to_string(v));
    seen[v] = 1;
  }
  if (loops[0].size() < 3) throw TopologyError(where + " has a boundary of fewer than 3 vertices");
  return loops[0];
}

std::vector<int> ordered_one_ring(const Mesh& mesh, const Topology& topology, int v, const std::string& chart_name) {
  std::unordered_map<int, int> next;  // a -> b for each incident face (v, a, b)
  const auto faces = topology.vertex_faces.row(v);
  for (int f : faces) {
    const Face& t = mesh.faces[f];
    const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    next[t[(k + 1) % 3]] = t[(k + 2) % 3];
  }
  std::vector<int> ring;
  if (faces.empty()) return ring;
  const int first = next.begin()->first;
  int current = first;
  do {
    ring.push_back(current);
    const auto it = next.find(current);
    if (it == next.end() || ring.size() > faces.size())
      throw TopologyError("chart '" + chart_name + "': the faces around vertex " + std::to_string(v) +
                          " do not form one closed fan");
    current = it->second;
  } while (current != first);
  if (ring.size() != faces.size())
    throw TopologyError("chart '" + chart_name + "': vertex " + std::to_string(v) + " has more than one fan of faces");
  return ring;
}

}  // namespace fa
