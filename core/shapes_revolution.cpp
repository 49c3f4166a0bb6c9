#include "core/shapes_revolution.hpp"

#include <cmath>

namespace fa::shapes {

Mesh surface_of_revolution(const std::vector<double>& z, const std::vector<double>& r, int slices) {
  const double pi = std::acos(-1.0);
  Mesh mesh;
  const int rings = static_cast<int>(z.size()) - 2;
  mesh.positions.push_back(Vec3(0, 0, z.front()));
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < slices; ++j) {
      const double a = 2 * pi * j / slices;
      mesh.positions.push_back(Vec3(r[i] * std::cos(a), r[i] * std::sin(a), z[i]));
    }
  mesh.positions.push_back(Vec3(0, 0, z.back()));
  const int top = mesh.num_vertices() - 1;
  auto at = [&](int ring, int j) { return 1 + (ring - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) mesh.faces.push_back({0, at(1, j + 1), at(1, j)});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < slices; ++j) {
      mesh.faces.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      mesh.faces.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (int j = 0; j < slices; ++j) mesh.faces.push_back({top, at(rings, j), at(rings, j + 1)});
  return mesh;
}

Mesh capsule(double radius, double length, int slices, int rings, int cap_rings) {
  const double pi = std::acos(-1.0);
  std::vector<double> z, r;
  for (int i = 0; i <= cap_rings; ++i) {  // bottom cap, from the pole to the equator
    const double a = -0.5 * pi + 0.5 * pi * i / cap_rings;
    z.push_back(-0.5 * length + radius * std::sin(a));
    r.push_back(radius * std::cos(a));
  }
  for (int i = 1; i < rings; ++i) {
    z.push_back(-0.5 * length + length * i / rings);
    r.push_back(radius);
  }
  for (int i = 0; i <= cap_rings; ++i) {  // top cap, from the equator to the pole
    const double a = 0.5 * pi * i / cap_rings;
    z.push_back(0.5 * length + radius * std::sin(a));
    r.push_back(radius * std::cos(a));
  }
  r.front() = r.back() = 0.0;
  return surface_of_revolution(z, r, slices);
}

}  // namespace fa::shapes
