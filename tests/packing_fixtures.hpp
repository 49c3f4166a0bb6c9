#pragma once
// Flat charts of assorted shapes and sizes for the packing tests and benchmarks: ellipses, L
// shapes and bent strips (non-convex, with gaps worth filling), each with its 3D geometry in the
// z = 0 plane and texture coordinates that are a rotated, arbitrarily scaled copy of it (as a
// parameterizer would leave them).

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/chart.hpp"
#include "core/shapes.hpp"

namespace fa::fixtures {

inline ChartUV flat_chart(Mesh mesh, double uv_scale, double uv_angle) {
  ChartUV chart;
  chart.uv.reserve(mesh.positions.size());
  const Eigen::Rotation2Dd rotation(uv_angle);
  for (const Vec3& p : mesh.positions) chart.uv.push_back(uv_scale * (rotation * Vec2(p.x(), p.y())));
  static_cast<TrackedMesh&>(chart.chart) = TrackedMesh::from_input(std::move(mesh));
  return chart;
}

//! `count` charts drawn with a fixed seed; sizes (3D) spread over a factor of about ten.
inline std::vector<ChartUV> assorted_charts(int count, unsigned seed = 7) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ChartUV> charts;
  for (int i = 0; i < count; ++i) {
    const double size = std::exp(std::log(10.0) * unit(random));
    const double aspect = 1.0 + 3.0 * unit(random);
    Mesh mesh;
    switch (i % 3) {
      case 0: {  // ellipse
        mesh = shapes::disk(4, 24, 1.0);
        for (Vec3& p : mesh.positions) p = Vec3(p.x() * size * aspect, p.y() * size, 0.0);
        break;
      }
      case 1: {  // L shape: a grid with one quadrant's faces removed
        Mesh grid = shapes::grid(8, 8, size * aspect, size);
        for (const Face& face : grid.faces) {
          const Vec3 centre =
              (grid.positions[face[0]] + grid.positions[face[1]] + grid.positions[face[2]]) / 3.0;
          if (!(centre.x() > 0.5 * size * aspect && centre.y() > 0.5 * size)) mesh.faces.push_back(face);
        }
        mesh.positions = grid.positions;
        break;
      }
      default: {  // strip bent into a half ring
        mesh = shapes::grid(24, 3, 1.0, 1.0);
        for (Vec3& p : mesh.positions) {
          const double angle = std::numbers::pi * p.x();
          const double radius = size * (1.0 + 0.4 * p.y());
          p = Vec3(radius * std::cos(angle), radius * std::sin(angle), 0.0);
        }
        break;
      }
    }
    charts.push_back(
        flat_chart(std::move(mesh), 0.1 + 5.0 * unit(random), 2.0 * std::numbers::pi * unit(random)));
  }
  return charts;
}

}  // namespace fa::fixtures
