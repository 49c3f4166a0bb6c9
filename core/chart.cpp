#include "core/chart.hpp"

#include <algorithm>

namespace fa {

int TrackedMesh::num_input_faces() const {
  return static_cast<int>(std::count_if(face_source.begin(), face_source.end(), [](int f) { return f >= 0; }));
}

Chart make_chart(TrackedMesh mesh, std::string profile, int region) {
  Chart chart;
  static_cast<TrackedMesh&>(chart) = std::move(mesh);
  chart.profile = std::move(profile);
  chart.region = region;
  return chart;
}

TrackedMesh TrackedMesh::from_input(Mesh mesh) {
  TrackedMesh tracked;
  tracked.vertex_source.resize(mesh.positions.size());
  tracked.face_source.resize(mesh.faces.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) tracked.vertex_source[v] = static_cast<int>(v);
  for (size_t f = 0; f < mesh.faces.size(); ++f) tracked.face_source[f] = static_cast<int>(f);
  tracked.mesh = std::move(mesh);
  return tracked;
}

}  // namespace fa
