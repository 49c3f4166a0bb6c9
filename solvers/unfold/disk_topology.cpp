#include "solvers/unfold/disk_topology.hpp"

#include <unordered_map>

#include "core/errors.hpp"

namespace fa {

std::vector<int> disk_boundary_loop(const Mesh& mesh, const Topology& topology, const std::string& chart_name) {
  std::vector<int> loop;
  const std::string defect = disk_defect(mesh, topology, &loop);
  if (!defect.empty()) throw TopologyError("chart '" + chart_name + "' " + defect);
  return loop;
}

std::vector<int> ordered_one_ring(const Mesh& mesh, const Topology& topology, int v, const std::string& chart_name) {
  std::unordered_map<int, int> next;  // a -> b for each incident face (v, a, b)
  const auto faces = topology.vertex_faces.row(v);
  for (int f : faces) {
    const Face& t = mesh.faces[f];
    const int k = corner_of(t, v);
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
