#include "core/mesh.hpp"

namespace fa {

double face_area(const Mesh& mesh, int f) {
  const Face& t = mesh.faces[f];
  const Vec3& a = mesh.positions[t[0]];
  return 0.5 * (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a).norm();
}

Vec3 face_normal(const Mesh& mesh, int f) {
  const Face& t = mesh.faces[f];
  const Vec3& a = mesh.positions[t[0]];
  const Vec3 n = (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
  const double length = n.norm();
  return length > 0.0 ? Vec3(n / length) : Vec3::Zero();
}

double surface_area(const Mesh& mesh) {
  double area = 0.0;
  for (int f = 0; f < mesh.num_faces(); ++f) area += face_area(mesh, f);
  return area;
}

double signed_volume(const Mesh& mesh) {
  double volume = 0.0;
  for (const Face& t : mesh.faces)
    volume += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
  return volume;
}

std::vector<double> vertex_areas(const Mesh& mesh) {
  std::vector<double> area(mesh.positions.size(), 0.0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const double third = face_area(mesh, f) / 3.0;
    for (int v : mesh.faces[f]) area[v] += third;
  }
  return area;
}

BoundingBox bounding_box(const Mesh& mesh) {
  BoundingBox box;
  if (mesh.positions.empty()) return box;
  box.min = box.max = mesh.positions.front();
  for (const Vec3& p : mesh.positions) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

}  // namespace fa
