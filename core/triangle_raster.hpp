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
//! intersects (conservative rasterization: a cell the triangle merely touches counts; rounding
//! may add a cell, never lose one). Works for degenerate triangles too (a segment or a point still
//! occupies the cells it touches).
template <class Visit>
void rasterize_conservative(Vec2 a, Vec2 b, Vec2 c, int width, int height, Visit&& visit) {
  const Vec2 lo = a.cwiseMin(b).cwiseMin(c);
  const Vec2 hi = a.cwiseMax(b).cwiseMax(c);
  // Cells [x, x+1] x [y, y+1] overlapping the bounding box.
  const int x0 = std::max(0, static_cast<int>(std::ceil(lo.x() - 1.0)));
  const int x1 = std::min(width - 1, static_cast<int>(std::floor(hi.x())));
  const int y0 = std::max(0, static_cast<int>(std::ceil(lo.y() - 1.0)));
  const int y1 = std::min(height - 1, static_cast<int>(std::floor(hi.y())));
  if (x0 > x1 || y0 > y1) return;
  const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (area2 < 0.0) std::swap(b, c);
  const Vec2 corners[3] = {a, b, c};
  constexpr double kSlack = 1e-9;
  for (int y = y0; y <= y1; ++y) {
    // Separating axis test between the cell and the triangle along each edge normal, solved for
    // the range of x: the cell is on the inner side of edge p->q (inward normal n) unless even
    // its corner farthest along n is outside, i.e. n·(x, y) + max(n_x, 0) + max(n_y, 0) - n·p >= 0.
    double from = x0, to = x1;
    for (int e = 0; e < 3 && from <= to; ++e) {
      const Vec2& p = corners[e];
      const Vec2& q = corners[(e + 1) % 3];
      Vec2 normal(p.y() - q.y(), q.x() - p.x());
      if (normal.squaredNorm() == 0.0) continue;
      const double scale = 1.0 / normal.cwiseAbs().maxCoeff();
      normal *= scale;
      const double constant =
          normal.y() * y + std::max(normal.x(), 0.0) + std::max(normal.y(), 0.0) - normal.dot(p);
      if (area2 == 0.0) {
        // A segment: the cell must touch its line, i.e. lie on neither side strictly.
        const double low =
            normal.y() * y + std::min(normal.x(), 0.0) + std::min(normal.y(), 0.0) - normal.dot(p);
        // low + n_x x <= 0 <= constant + n_x x
        if (normal.x() > 0.0) {
          from = std::max(from, std::ceil(-constant / normal.x() - kSlack));
          to = std::min(to, std::floor(-low / normal.x() + kSlack));
        } else if (normal.x() < 0.0) {
          from = std::max(from, std::ceil(-low / normal.x() - kSlack));
          to = std::min(to, std::floor(-constant / normal.x() + kSlack));
        } else if (constant < -kSlack || low > kSlack) {
          to = from - 1;
        }
        continue;
      }
      if (normal.x() > 0.0) {
        from = std::max(from, std::ceil(-constant / normal.x() - kSlack));
      } else if (normal.x() < 0.0) {
        to = std::min(to, std::floor(-constant / normal.x() + kSlack));
      } else if (constant < -kSlack) {
        to = from - 1;
      }
    }
    for (int x = static_cast<int>(from); x <= static_cast<int>(to); ++x) visit(x, y);
  }
}

}  // namespace fa
