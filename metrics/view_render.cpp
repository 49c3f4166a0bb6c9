#include "metrics/view_render.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/triangle_raster.hpp"

namespace fa {

std::vector<Vec3> dodecahedron_directions() {
  const double phi = std::numbers::phi, inv = 1.0 / std::numbers::phi;
  std::vector<Vec3> directions;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) directions.emplace_back(sx, sy, sz);
  for (int s1 : {-1, 1})
    for (int s2 : {-1, 1}) {
      directions.emplace_back(0.0, s1 * inv, s2 * phi);
      directions.emplace_back(s1 * inv, s2 * phi, 0.0);
      directions.emplace_back(s1 * phi, 0.0, s2 * inv);
    }
  for (Vec3& d : directions) d.normalize();
  return directions;
}

std::vector<Vec3> view_directions(int count) {
  if (count == 20) return dodecahedron_directions();
  std::vector<Vec3> directions;
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    directions.emplace_back(r * std::cos(golden_angle * i), r * std::sin(golden_angle * i), z);
  }
  return directions;
}

OrthographicCamera OrthographicCamera::looking_at(const Mesh& mesh, const Vec3& direction, int size) {
  OrthographicCamera camera;
  const BoundingBox box = bounding_box(mesh);
  camera.centre = 0.5 * (box.min + box.max);
  camera.radius = std::max(1.05 * 0.5 * box.diagonal(), 1e-300);
  camera.direction = direction.normalized();
  // y up, the convention of most model files; z when looking along y.
  const Vec3 world_up = std::abs(camera.direction.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitZ();
  camera.right = world_up.cross(camera.direction).normalized();
  camera.up = camera.direction.cross(camera.right);
  camera.size = size;
  return camera;
}

Vec3 OrthographicCamera::project(const Vec3& p) const {
  const Vec3 q = p - centre;
  const double scale = size / (2.0 * radius);
  return Vec3((q.dot(right) + radius) * scale, (q.dot(up) + radius) * scale, q.dot(direction));
}

ViewBuffer render_view(const Mesh& mesh, const OrthographicCamera& camera) {
  ViewBuffer view;
  view.camera = camera;
  const size_t pixels = static_cast<size_t>(camera.size) * camera.size;
  view.face.assign(pixels, -1);
  view.depth.assign(pixels, -std::numeric_limits<double>::infinity());
  view.barycentric.assign(pixels, Vec3::Zero());
  std::vector<Vec3> projected(mesh.positions.size());
  for (size_t v = 0; v < projected.size(); ++v) projected[v] = camera.project(mesh.positions[v]);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Face& face = mesh.faces[f];
    const Vec3& a = projected[face[0]];
    const Vec3& b = projected[face[1]];
    const Vec3& c = projected[face[2]];
    rasterize_pixel_centres(a.head<2>(), b.head<2>(), c.head<2>(), camera.size, camera.size,
                            [&](int x, int y, const Vec3& w) {
                              const double depth = w[0] * a.z() + w[1] * b.z() + w[2] * c.z();
                              const size_t i = static_cast<size_t>(y) * camera.size + x;
                              // Faces are visited in index order, so a strict test keeps the
                              // lower index on ties.
                              if (depth > view.depth[i]) {
                                view.depth[i] = depth;
                                view.face[i] = f;
                                view.barycentric[i] = w;
                              }
                            });
  }
  return view;
}

}  // namespace fa
