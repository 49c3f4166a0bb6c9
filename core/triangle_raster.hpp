#pragma once
// Scan conversion of 2D triangles onto a pixel grid, shared by the grid packer (which needs every
// cell a triangle touches), the texture baker and the renderer (which need the pixel centres a
// triangle covers, with barycentric coordinates). Pixel (x, y) is the square [x, x+1] x [y, y+1].

#include <algorithm>
#include <cmath>

#include "core/mesh.hpp"

namespace fa {

//! Calls visit(x, y, barycentric) for every pixel of a width x height grid whose centre
//! (x + 0.5, y + 0.5) lies in the closed triangle abc (either winding); `barycentric` holds the
//! weights of a, b, c. Degenerate triangles cover nothing. Pixels on a shared edge are visited by
//! both triangles, which suits baking and z-buffered rendering (the later write is equivalent).
template <class Visit>
void rasterize_pixel_centres(const Vec2& a, const Vec2& b, const Vec2& c, int width, int height,
                             Visit&& visit) {
  const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (!(std::abs(area2) > 1e-300)) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}) - 0.5)));
  const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}) - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}) - 0.5)));
  const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}) - 0.5)));
  // A relative tolerance keeps centres exactly on an edge inside despite rounding.
  const double tolerance = -1e-12 * std::abs(area2);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Vec2 p(x + 0.5, y + 0.5);
      const double wa = ((b - p).x() * (c - p).y() - (b - p).y() * (c - p).x()) / area2;
      const double wb = ((c - p).x() * (a - p).y() - (c - p).y() * (a - p).x()) / area2;
      const double wc = 1.0 - wa - wb;
      if (wa * std::abs(area2) >= tolerance && wb * std::abs(area2) >= tolerance &&
          wc * std::abs(area2) >= tolerance)
        visit(x, y, Vec3(wa, wb, wc));
    }
  }
}

//! Calls visit(x, y) for every cell of a width x height grid that the closed triangle abc
//! intersects (conservative rasterization: a cell the triangle merely touches counts). Works for
//! degenerate triangles too (a segment or a point still occupies the cells it touches).
template <class Visit>
void rasterize_conservative(const Vec2& a, const Vec2& b, const Vec2& c, int width, int height,
                            Visit&& visit) {
  const Vec2 lo = a.cwiseMin(b).cwiseMin(c);
  const Vec2 hi = a.cwiseMax(b).cwiseMax(c);
  const int x0 = std::max(0, static_cast<int>(std::floor(lo.x())) - 1);
  const int x1 = std::min(width - 1, static_cast<int>(std::floor(hi.x())));
  const int y0 = std::max(0, static_cast<int>(std::floor(lo.y())) - 1);
  const int y1 = std::min(height - 1, static_cast<int>(std::floor(hi.y())));
  const Vec2 corners[3] = {a, b, c};
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      // Separating axis test between the closed cell and the triangle: the cell's two axes
      // (bounding boxes overlap) and the three edge normals.
      if (hi.x() < x || lo.x() > x + 1 || hi.y() < y || lo.y() > y + 1) continue;
      bool separated = false;
      for (int e = 0; e < 3 && !separated; ++e) {
        const Vec2& p = corners[e];
        const Vec2& q = corners[(e + 1) % 3];
        const Vec2 normal(q.y() - p.y(), p.x() - q.x());
        if (normal.squaredNorm() == 0.0) continue;
        const double offset = normal.dot(p);
        const double third = normal.dot(corners[(e + 2) % 3]) - offset;
        // Project the cell onto the normal; separated if the whole cell lies on the far side.
        const double c0 = normal.dot(Vec2(x, y)) - offset;
        const double c1 = normal.dot(Vec2(x + 1, y)) - offset;
        const double c2 = normal.dot(Vec2(x, y + 1)) - offset;
        const double c3 = normal.dot(Vec2(x + 1, y + 1)) - offset;
        const double cmin = std::min({c0, c1, c2, c3});
        const double cmax = std::max({c0, c1, c2, c3});
        if (third >= 0.0 ? cmax < 0.0 : cmin > 0.0) separated = true;
        if (third == 0.0 && (cmax < 0.0 || cmin > 0.0)) separated = true;
      }
      if (!separated) visit(x, y);
    }
  }
}

}  // namespace fa
