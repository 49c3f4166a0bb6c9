#include "segmenters/crease_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fa {

std::vector<double> vertex_angle_defects(const Mesh& mesh) {
  std::vector<double> defect(mesh.positions.size(), 0.0);
  std::vector<char> used(mesh.positions.size(), 0);
  for (const Face& face : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = mesh.positions[face[(k + 1) % 3]] - mesh.positions[face[k]];
      const Vec3 b = mesh.positions[face[(k + 2) % 3]] - mesh.positions[face[k]];
      const double norms = a.norm() * b.norm();
      used[face[k]] = 1;
      if (norms > 0.0) defect[face[k]] -= std::acos(std::clamp(a.dot(b) / norms, -1.0, 1.0));
    }
  for (size_t v = 0; v < defect.size(); ++v)
    if (used[v]) defect[v] += 2.0 * std::numbers::pi;
  return defect;
}

std::vector<char> boundary_vertices(const Topology& topology) {
  std::vector<char> on_boundary(topology.vertex_faces.num_rows(), 0);
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.is_boundary_edge(e)) on_boundary[topology.edges[e][0]] = on_boundary[topology.edges[e][1]] = 1;
  return on_boundary;
}

CreaseProfile measure_crease_profile(const Mesh& component, const Topology& topology,
                                     const CreaseProfileOptions& options) {
  const int n = component.num_faces();
  std::vector<Vec3> normal(n);
  std::vector<double> area(n);
  for (int f = 0; f < n; ++f) {
    const Face& face = component.faces[f];
    const Vec3 cross = (component.positions[face[1]] - component.positions[face[0]])
                           .cross(component.positions[face[2]] - component.positions[face[0]]);
    area[f] = 0.5 * cross.norm();
    normal[f] = area[f] > 0.0 ? Vec3(cross.normalized()) : Vec3::Zero();
  }
  const double same = std::cos(options.flat_degrees * std::numbers::pi / 180.0);
  double total_area = 0.0, flat_area = 0.0;
  for (int f = 0; f < n; ++f) {
    total_area += area[f];
    for (int g : topology.face_neighbors[f])
      if (g >= 0 && area[g] > 0.0 && normal[f].dot(normal[g]) >= same) {
        flat_area += area[f];
        break;
      }
  }
  const double crease = std::cos(options.crease_degrees * std::numbers::pi / 180.0);
  int inner_edges = 0, sharp_edges = 0;
  for (int e = 0; e < topology.num_edges(); ++e) {
    const std::span<const int> faces = topology.edge_faces.row(e);
    if (faces.size() != 2 || !(area[faces[0]] > 0.0) || !(area[faces[1]] > 0.0)) continue;
    ++inner_edges;
    if (normal[faces[0]].dot(normal[faces[1]]) < crease) ++sharp_edges;
  }
  CreaseProfile profile;
  profile.flat_share = total_area > 0.0 ? flat_area / total_area : 0.0;
  profile.sharp_share = inner_edges > 0 ? static_cast<double>(sharp_edges) / inner_edges : 0.0;
  profile.man_made = profile.flat_share >= options.min_flat_share && profile.sharp_share >= options.min_sharp_share;
  return profile;
}

}  // namespace fa
