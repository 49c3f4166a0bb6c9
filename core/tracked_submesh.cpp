#include "core/tracked_submesh.hpp"

#include "core/topology.hpp"

namespace fa {

TrackedMesh extract_tracked_submesh(const TrackedMesh& mesh, std::span<const int> faces) {
  Submesh submesh = extract_submesh(mesh.mesh, faces);
  TrackedMesh result;
  result.vertex_source.reserve(submesh.vertex_source.size());
  for (int v : submesh.vertex_source) result.vertex_source.push_back(mesh.vertex_source[v]);
  result.face_source.reserve(submesh.face_source.size());
  for (int f : submesh.face_source) result.face_source.push_back(mesh.face_source[f]);
  result.mesh = std::move(submesh.mesh);
  return result;
}

std::vector<TrackedMesh> split_tracked_components(const TrackedMesh& mesh) {
  const ComponentLabels labels = connected_components(mesh.mesh);
  std::vector<std::vector<int>> faces(labels.count);
  for (int f = 0; f < mesh.mesh.num_faces(); ++f) faces[labels.face_component[f]].push_back(f);
  std::vector<TrackedMesh> parts;
  parts.reserve(labels.count);
  for (const std::vector<int>& list : faces) parts.push_back(extract_tracked_submesh(mesh, list));
  return parts;
}

}  // namespace fa
