#include "segmenters/disk_cut.hpp"

#include <algorithm>
#include <cmath>

#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/mesh_paths.hpp"
#include "core/topology.hpp"
#include "core/tree_cotree.hpp"

namespace fa {
namespace {

// The reached vertex farthest from the sources of `paths` (lowest index on ties).
int farthest_vertex(const EdgePaths& paths) {
  int best = -1;
  for (int v = 0; v < static_cast<int>(paths.distance.size()); ++v)
    if (std::isfinite(paths.distance[v]) && (best < 0 || paths.distance[v] > paths.distance[best])) best = v;
  return best;
}

}  // namespace

std::vector<std::array<int, 2>> disk_cut_graph(const Mesh& mesh) {
  if (mesh.faces.empty()) throw TopologyError("disk-cut: the component has no faces");
  const Topology topology = build_topology(mesh);
  const ManifoldDefects defects = find_manifold_defects(mesh, topology);
  if (!defects.oriented_manifold())
    throw TopologyError("disk-cut: the component is not an oriented manifold (" +
                        std::to_string(defects.non_manifold_edges) + " non-manifold edges, " +
                        std::to_string(defects.non_manifold_vertices) + " non-manifold vertices, " +
                        std::to_string(defects.misoriented_edges) + " misoriented edges)");
  const std::vector<ComponentInfo> info = component_info(mesh);
  if (info.size() != 1)
    throw TopologyError("disk-cut: expected one connected component, got " + std::to_string(info.size()));
  if (info[0].euler_characteristic == 1 && info[0].boundary_loops == 1) return {};

  // Root at one end of an approximate diameter (two Dijkstra sweeps).
  const int start = mesh.faces[0][0];
  const int root = farthest_vertex(shortest_edge_paths(mesh, topology, std::vector<int>{start}));
  const TreeCotree tc = greedy_tree_cotree(mesh, topology, root);
  const EdgePaths& tree = tc.tree;
  const int ne = topology.num_edges();

  // Cutting along every edge C* does not cross leaves the faces glued along a tree: a disk. The
  // boundary is part of that cut graph and stays.
  std::vector<char> in_cut(ne, 0), keep(ne, 0);  // keep: never pruned
  for (int e = 0; e < ne; ++e) {
    in_cut[e] = !tc.in_cotree[e];
    keep[e] = topology.is_boundary_edge(e);
  }
  if (info[0].genus == 0 && info[0].boundary_loops == 0) {
    // A sphere has no loop to cut: pruning would take everything, so the cut is the diameter
    // path alone (at least two edges: a one-edge slit does not open the surface).
    std::fill(in_cut.begin(), in_cut.end(), 0);
    const int far = farthest_vertex(tree);
    std::vector<int> path;
    for (int v = far; v >= 0; v = tree.predecessor[v]) path.push_back(v);
    if (path.size() == 2)
      for (int w : topology.vertex_neighbors.row(far))
        if (w != root) {
          const int e = topology.find_edge(far, w);
          in_cut[e] = keep[e] = 1;
          break;
        }
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const int e = topology.find_edge(path[i], path[i + 1]);
      in_cut[e] = keep[e] = 1;
    }
  }

  // Prune dangling branches: they do not change the topology of the cut surface.
  std::vector<int> degree(mesh.num_vertices(), 0);
  for (int e = 0; e < ne; ++e)
    if (in_cut[e]) ++degree[topology.edges[e][0]], ++degree[topology.edges[e][1]];
  std::vector<int> stack;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (degree[v] == 1) stack.push_back(v);
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    if (degree[v] != 1) continue;
    for (int e : topology.vertex_edges.row(v)) {
      if (!in_cut[e]) continue;
      if (keep[e]) break;
      in_cut[e] = 0;
      --degree[v];
      const int other = topology.other_vertex(e, v);
      if (--degree[other] == 1) stack.push_back(other);
      break;
    }
  }

  std::vector<std::array<int, 2>> cut;
  for (int e = 0; e < ne; ++e)
    if (in_cut[e] && !topology.is_boundary_edge(e)) cut.push_back(topology.edges[e]);
  return cut;
}

Segmentation DiskCutSegmenter::segment(const Mesh& component, Progress& progress) const {
  progress.report("disk-cut", 0.0);
  const std::vector<std::array<int, 2>> cut = disk_cut_graph(component);
  Segmentation segmentation;
  Chart chart;
  if (cut.empty()) {
    static_cast<TrackedMesh&>(chart) = TrackedMesh::from_input(component);
  } else {
    static_cast<TrackedMesh&>(chart) = cut_along_edges(TrackedMesh::from_input(component), cut).mesh;
  }
  const std::vector<ComponentInfo> info = component_info(chart.mesh);
  if (info.size() != 1 || info[0].euler_characteristic != 1 || info[0].boundary_loops != 1)
    throw TopologyError("disk-cut: cutting along " + std::to_string(cut.size()) +
                        " edges did not give a disk (chi " +
                        std::to_string(info.empty() ? 0 : info[0].euler_characteristic) + ")");
  double cut_length = 0.0;
  for (const auto& [a, b] : cut) cut_length += (component.positions[a] - component.positions[b]).norm();
  const ComponentInfo before = component_info(component)[0];
  segmentation.diagnostics = {{"genus", before.genus},
                              {"boundary_loops", before.boundary_loops},
                              {"cut_edges", cut.size()},
                              {"cut_length", cut_length}};
  segmentation.cut_edges = cut;
  segmentation.charts.push_back(std::move(chart));
  progress.report("disk-cut", 1.0);
  return segmentation;
}

}  // namespace fa
