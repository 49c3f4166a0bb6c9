#include "core/shapes.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace fa::shapes {
namespace {

constexpr double kPi = std::numbers::pi;

// A band of quads between row r and r+1 of a (rows x cols) vertex lattice, wrapping around in the
// column direction when `wrap` is set; `at(r, c)` gives vertex indices. The triangles face the
// side of (column direction) x (row direction), or the other side when `flip` is set.
template <class Index>
void add_quads(Mesh& mesh, int rows, int cols, bool wrap, Index at, bool flip = false) {
  const int quad_cols = wrap ? cols : cols - 1;
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c < quad_cols; ++c) {
      const int c1 = (c + 1) % cols;
      const int a = at(r, c), b = at(r, c1), d = at(r + 1, c), e = at(r + 1, c1);
      if (flip) {
        mesh.faces.push_back({a, e, b});
        mesh.faces.push_back({a, d, e});
      } else {
        mesh.faces.push_back({a, b, e});
        mesh.faces.push_back({a, e, d});
      }
    }
}

}  // namespace

Mesh grid(int nx, int ny, double width, double height) {
  Mesh mesh;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      mesh.positions.emplace_back(width * i / nx, height * j / ny, 0.0);
  add_quads(mesh, ny + 1, nx + 1, false, [&](int r, int c) { return r * (nx + 1) + c; });
  return mesh;
}

Mesh disk(int rings, int segments, double radius) {
  Mesh mesh;
  mesh.positions.emplace_back(0.0, 0.0, 0.0);
  for (int r = 1; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double angle = 2.0 * kPi * s / segments;
      const double rho = radius * r / rings;
      mesh.positions.emplace_back(rho * std::cos(angle), rho * std::sin(angle), 0.0);
    }
  for (int s = 0; s < segments; ++s) mesh.faces.push_back({0, 1 + s, 1 + (s + 1) % segments});
  add_quads(mesh, rings, segments, true, [&](int r, int c) { return 1 + r * segments + c; }, true);
  return mesh;
}

Mesh cube(int n) {
  Mesh mesh;
  // Each face: a grid on [-1,1]^2 mapped by (origin, u axis, v axis) with u x v pointing outward.
  const Vec3 axes[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  std::map<std::tuple<long, long, long>, int> index;  // welds the shared edges of the six faces
  auto vertex = [&](const Vec3& p) {
    const auto key = std::make_tuple(std::lround(p.x() * n), std::lround(p.y() * n), std::lround(p.z() * n));
    auto [it, inserted] = index.try_emplace(key, mesh.num_vertices());
    if (inserted) mesh.positions.push_back(p);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      const Vec3 normal = sign * axes[axis];
      const Vec3 u = axes[(axis + 1) % 3];
      const Vec3 v = normal.cross(u);
      std::vector<int> ids((n + 1) * (n + 1));
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
          ids[j * (n + 1) + i] = vertex(normal + (2.0 * i / n - 1.0) * u + (2.0 * j / n - 1.0) * v);
      add_quads(mesh, n + 1, n + 1, false, [&](int r, int c) { return ids[r * (n + 1) + c]; });
    }
  return mesh;
}

Mesh icosphere(int subdivisions) {
  Mesh mesh;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const double base[12][3] = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : base) mesh.positions.push_back(Vec3(p[0], p[1], p[2]).normalized());
  mesh.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                {3, 8, 9},   {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      auto [it, inserted] = midpoint.try_emplace({std::min(a, b), std::max(a, b)}, mesh.num_vertices());
      if (inserted) mesh.positions.push_back((mesh.positions[a] + mesh.positions[b]).normalized());
      return it->second;
    };
    std::vector<Face> faces;
    faces.reserve(mesh.faces.size() * 4);
    for (const Face& f : mesh.faces) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      faces.push_back({f[0], ab, ca});
      faces.push_back({f[1], bc, ab});
      faces.push_back({f[2], ca, bc});
      faces.push_back({ab, bc, ca});
    }
    mesh.faces = std::move(faces);
  }
  return mesh;
}

Mesh ellipsoid(double a, double b, double c, int subdivisions) {
  Mesh mesh = icosphere(subdivisions);
  for (Vec3& p : mesh.positions) p = Vec3(a * p.x(), b * p.y(), c * p.z());
  return mesh;
}

Mesh uv_sphere(int stacks, int slices) {
  Mesh mesh;
  mesh.positions.emplace_back(0.0, 0.0, 1.0);
  for (int i = 1; i < stacks; ++i) {
    const double theta = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2.0 * kPi * j / slices;
      mesh.positions.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                  std::cos(theta));
    }
  }
  const int south = mesh.num_vertices();
  mesh.positions.emplace_back(0.0, 0.0, -1.0);
  auto ring = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) mesh.faces.push_back({0, ring(1, j), ring(1, j + 1)});
  add_quads(mesh, stacks - 1, slices, true, [&](int r, int c) { return ring(r + 1, c); }, true);
  for (int j = 0; j < slices; ++j) mesh.faces.push_back({south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
  return mesh;
}

Mesh torus(double R, double r, int segments_around, int segments_tube) {
  Mesh mesh;
  for (int i = 0; i < segments_around; ++i) {
    const double u = 2.0 * kPi * i / segments_around;
    for (int j = 0; j < segments_tube; ++j) {
      const double v = 2.0 * kPi * j / segments_tube;
      mesh.positions.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                  r * std::sin(v));
    }
  }
  // Rows wrap as well: add the band between the last and the first row by hand.
  auto at = [&](int i, int j) { return (i % segments_around) * segments_tube + (j % segments_tube); };
  for (int i = 0; i < segments_around; ++i)
    for (int j = 0; j < segments_tube; ++j) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      mesh.faces.push_back({a, b, c});
      mesh.faces.push_back({a, c, d});
    }
  return mesh;
}

Mesh open_cylinder(double radius, double height, int segments_around, int segments_height) {
  Mesh mesh;
  for (int i = 0; i <= segments_height; ++i)
    for (int j = 0; j < segments_around; ++j) {
      const double phi = 2.0 * kPi * j / segments_around;
      mesh.positions.emplace_back(radius * std::cos(phi), radius * std::sin(phi), height * i / segments_height);
    }
  add_quads(mesh, segments_height + 1, segments_around, true,
            [&](int r, int c) { return r * segments_around + c; });
  return mesh;
}

Mesh open_cone(double radius, double height, int segments_around, int segments_height) {
  Mesh mesh;
  for (int i = 0; i < segments_height; ++i) {
    const double s = 1.0 - static_cast<double>(i) / segments_height;  // 1 at the base
    for (int j = 0; j < segments_around; ++j) {
      const double phi = 2.0 * kPi * j / segments_around;
      mesh.positions.emplace_back(s * radius * std::cos(phi), s * radius * std::sin(phi), (1.0 - s) * height);
    }
  }
  const int apex = mesh.num_vertices();
  mesh.positions.emplace_back(0.0, 0.0, height);
  add_quads(mesh, segments_height, segments_around, true, [&](int r, int c) { return r * segments_around + c; });
  const int last = (segments_height - 1) * segments_around;
  for (int j = 0; j < segments_around; ++j)
    mesh.faces.push_back({last + j, last + (j + 1) % segments_around, apex});
  return mesh;
}

}  // namespace fa::shapes
