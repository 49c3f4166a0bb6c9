#include "metrics/seam_length.hpp"

#include <cmath>

#include "core/topology.hpp"

namespace fa {
namespace {

// The texture corner face f gives mesh vertex v (a corner of f).
int uv_corner(const Mesh& mesh, const std::vector<Face>& uv_faces, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (mesh.faces[f][k] == v) return uv_faces[f][k];
  return -1;
}

}  // namespace

nlohmann::json SeamStats::to_json() const {
  return {{"edges", edges}, {"length", length}, {"length_over_sqrt_area", relative_length}};
}

SeamStats measure_seams(const Mesh& mesh, const std::vector<Face>& uv_faces) {
  const Topology topology = build_topology(mesh);
  SeamStats stats;
  for (int e = 0; e < topology.num_edges(); ++e) {
    const std::span<const int> faces = topology.edge_faces.row(e);
    if (faces.size() < 2) continue;
    bool seam = false;
    for (int v : topology.edges[e])
      for (size_t i = 1; i < faces.size(); ++i)
        seam = seam || uv_corner(mesh, uv_faces, faces[i], v) != uv_corner(mesh, uv_faces, faces[0], v);
    if (!seam) continue;
    ++stats.edges;
    stats.length += (mesh.positions[topology.edges[e][0]] - mesh.positions[topology.edges[e][1]]).norm();
  }
  const double area = surface_area(mesh);
  stats.relative_length = area > 0.0 ? stats.length / std::sqrt(area) : 0.0;
  return stats;
}

}  // namespace fa
