#include "core/shapes_protrusions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "core/errors.hpp"

namespace fa::shapes {

ProtrusionShape sphere_with_four_arms(const SphereWithArmsOptions& options) {
  const int n = options.face_subdivisions, k = options.arm_width;
  if (n < 4 || n % 2 != 0 || k < 2 || k % 2 != 0 || k >= n || !(options.radius > 0.0) ||
      !(options.arm_length > 0.0))
    throw ConfigError(
        "sphere_with_four_arms: face_subdivisions and arm_width must be even with 2 <= arm_width < "
        "face_subdivisions, radius and arm_length positive");
  ProtrusionShape shape;
  Mesh& mesh = shape.mesh;
  // Cube-sphere: lattice points (i, j, l) in [0, n]^3 on the cube surface, shared between faces.
  std::map<std::array<int, 3>, int> lattice_index;
  const auto vertex = [&](std::array<int, 3> p) {
    const auto [it, inserted] = lattice_index.try_emplace(p, mesh.num_vertices());
    if (inserted) {
      const Vec3 cube(2.0 * p[0] / n - 1.0, 2.0 * p[1] / n - 1.0, 2.0 * p[2] / n - 1.0);
      mesh.positions.push_back(options.radius * cube.normalized());
    }
    return it->second;
  };
  const int lo = (n - k) / 2, hi = (n + k) / 2;
  struct Arm {
    int axis, sign;
    std::vector<int> loop;
  };
  std::vector<Arm> arms;
  for (int axis = 0; axis < 3; ++axis)
    for (const int sign : {1, -1}) {
      // Face coordinates (u, v) along the next two axes: e_u x e_v = e_axis.
      const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
      const auto at = [&](int u, int v) {
        std::array<int, 3> p{};
        p[axis] = sign > 0 ? n : 0;
        p[u_axis] = u;
        p[v_axis] = v;
        return vertex(p);
      };
      const bool has_arm = axis < 2;
      for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
          if (has_arm && u >= lo && u < hi && v >= lo && v < hi) continue;
          const int a = at(u, v), b = at(u + 1, v), c = at(u + 1, v + 1), d = at(u, v + 1);
          if (sign > 0) {
            mesh.faces.push_back({a, b, c});
            mesh.faces.push_back({a, c, d});
          } else {
            mesh.faces.push_back({a, c, b});
            mesh.faces.push_back({a, d, c});
          }
        }
      if (!has_arm) continue;
      Arm arm{axis, sign, {}};
      for (int u = lo; u <= hi; ++u)
        for (int v = lo; v <= hi; ++v)
          if (u == lo || u == hi || v == lo || v == hi) arm.loop.push_back(at(u, v));
      arms.push_back(std::move(arm));
    }

  for (Arm& arm : arms) {
    Vec3 direction = Vec3::Zero();
    direction[arm.axis] = arm.sign;
    // Right-handed frame (e1, e2, direction): ring vertices go counter-clockwise about the arm.
    Vec3 e1 = Vec3::Zero();
    e1[(arm.axis + 1) % 3] = 1.0;
    const Vec3 e2 = direction.cross(e1);
    const auto angle = [&](int v) {
      const Vec3& p = mesh.positions[v];
      return std::atan2(p.dot(e2), p.dot(e1));
    };
    std::sort(arm.loop.begin(), arm.loop.end(), [&](int a, int b) { return angle(a) < angle(b); });
    double ring_radius = 0.0, start = 0.0;
    std::vector<double> angles;
    for (const int v : arm.loop) {
      const Vec3& p = mesh.positions[v];
      ring_radius += (p - p.dot(direction) * direction).norm() / arm.loop.size();
      start = std::max(start, p.dot(direction));
      angles.push_back(angle(v));
    }
    const int ring_size = static_cast<int>(arm.loop.size());
    const double spacing = 2.0 * std::numbers::pi * ring_radius / ring_size;
    const int cylinder_rings = std::max(1, static_cast<int>(std::lround(options.arm_length / spacing)));
    const int cap_rings = std::max(2, static_cast<int>(std::lround(0.5 * std::numbers::pi * ring_radius / spacing)));
    std::vector<int> previous = arm.loop;
    const auto add_ring = [&](double axial, double radius) {
      std::vector<int> ring;
      for (const double a : angles) {
        ring.push_back(mesh.num_vertices());
        mesh.positions.push_back(axial * direction + radius * (std::cos(a) * e1 + std::sin(a) * e2));
      }
      for (int i = 0; i < ring_size; ++i) {
        const int j = (i + 1) % ring_size;
        mesh.faces.push_back({previous[i], previous[j], ring[j]});
        mesh.faces.push_back({previous[i], ring[j], ring[i]});
      }
      previous = ring;
    };
    const double end = start + options.arm_length;
    for (int r = 1; r <= cylinder_rings; ++r) add_ring(start + options.arm_length * r / cylinder_rings, ring_radius);
    for (int r = 1; r < cap_rings; ++r) {
      const double phi = 0.5 * std::numbers::pi * r / cap_rings;
      add_ring(end + ring_radius * std::sin(phi), ring_radius * std::cos(phi));
    }
    const int tip = mesh.num_vertices();
    mesh.positions.push_back((end + ring_radius) * direction);
    for (int i = 0; i < ring_size; ++i) mesh.faces.push_back({previous[i], previous[(i + 1) % ring_size], tip});
    shape.tips.push_back(tip);
  }
  return shape;
}

}  // namespace fa::shapes
