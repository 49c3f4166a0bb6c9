#include "core/mesh_paths.hpp"

#include <algorithm>
#include <limits>
#include <queue>
#include <string>

#include "core/errors.hpp"

namespace fa {

EdgePaths shortest_edge_paths(const Mesh& mesh, const Topology& topology, std::span<const int> sources,
                              const EdgePathOptions& options) {
  const int nv = mesh.num_vertices();
  EdgePaths paths;
  paths.distance.assign(nv, std::numeric_limits<double>::infinity());
  paths.predecessor.assign(nv, -1);
  std::vector<char> is_target(options.targets.empty() ? 0 : nv, 0);
  for (int t : options.targets)
    if (t >= 0 && t < nv) is_target[t] = 1;
  std::vector<char> is_wanted(options.wanted.empty() ? 0 : nv, 0);
  int wanted_left = 0;
  for (int w : options.wanted)
    if (w >= 0 && w < nv && !is_wanted[w]) {
      is_wanted[w] = 1;
      ++wanted_left;
    }

  // (distance, vertex) with ties broken by vertex index, so equal-length paths are deterministic.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (int s : sources) {
    if (s < 0 || s >= nv) throw InputError("shortest_edge_paths: source " + std::to_string(s) + " is not a vertex");
    if (paths.distance[s] > 0.0) {
      paths.distance[s] = 0.0;
      queue.emplace(0.0, s);
    }
  }
  const auto edge_allowed = [&](int e) {
    if (options.allowed_faces.empty() && options.allowed_edges.empty()) return true;
    if (!options.allowed_edges.empty() && options.allowed_edges[e]) return true;
    if (options.allowed_faces.empty()) return false;
    for (int f : topology.edge_faces.row(e))
      if (options.allowed_faces[f]) return true;
    return false;
  };
  std::vector<char> settled(nv, 0);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (settled[v]) continue;
    settled[v] = 1;
    if (!is_target.empty() && is_target[v]) {
      paths.reached_target = v;
      break;
    }
    if (!is_wanted.empty() && is_wanted[v] && --wanted_left == 0) break;
    if (!options.terminal_vertices.empty() && options.terminal_vertices[v] && paths.predecessor[v] >= 0) continue;
    const auto neighbors = topology.vertex_neighbors.row(v);
    const auto edges = topology.vertex_edges.row(v);
    for (size_t i = 0; i < neighbors.size(); ++i) {
      const int w = neighbors[i];
      if (settled[w]) continue;
      if (!options.allowed_vertices.empty() && !options.allowed_vertices[w]) continue;
      if (!edge_allowed(edges[i])) continue;
      const double candidate = d + (mesh.positions[w] - mesh.positions[v]).norm();
      if (candidate < paths.distance[w]) {
        paths.distance[w] = candidate;
        paths.predecessor[w] = v;
        queue.emplace(candidate, w);
      }
    }
  }
  return paths;
}

std::vector<int> extract_edge_path(const EdgePaths& paths, int target) {
  if (target < 0 || target >= static_cast<int>(paths.distance.size()) ||
      paths.distance[target] == std::numeric_limits<double>::infinity())
    return {};
  std::vector<int> path;
  // A predecessor chain is a tree path, so it is at most #V long.
  for (int v = target; v >= 0 && path.size() <= paths.distance.size(); v = paths.predecessor[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<int> shortest_edge_path(const Mesh& mesh, const Topology& topology, int from, int to,
                                    EdgePathOptions options) {
  const int target[1] = {to};
  options.targets = target;
  const int source[1] = {from};
  return extract_edge_path(shortest_edge_paths(mesh, topology, source, options), to);
}

double polyline_length(const Mesh& mesh, std::span<const int> vertices, bool closed) {
  double length = 0.0;
  for (size_t i = 0; i + 1 < vertices.size(); ++i)
    length += (mesh.positions[vertices[i + 1]] - mesh.positions[vertices[i]]).norm();
  if (closed && vertices.size() > 1) length += (mesh.positions[vertices.front()] - mesh.positions[vertices.back()]).norm();
  return length;
}

}  // namespace fa
