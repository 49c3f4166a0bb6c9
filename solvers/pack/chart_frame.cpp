#include "solvers/pack/chart_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "core/triangle_raster.hpp"

namespace fa {
namespace {

//! Turns closer than this (radians, about 1 degree) to a base angle add no frame of their own.
constexpr double kSameTurn = 0.0175;

double signed_area(const Vec2& a, const Vec2& b, const Vec2& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](const Vec2& p, const Vec2& q) { return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  size_t k = 0;
  auto cross = [](const Vec2& o, const Vec2& p, const Vec2& q) {
    return (p - o).x() * (q - o).y() - (p - o).y() * (q - o).x();
  };
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

//! The rotation that makes the minimum-area bounding rectangle of `points` axis aligned.
Eigen::Matrix2d minimum_rectangle_rotation(const std::vector<Vec2>& hull) {
  Eigen::Matrix2d best = Eigen::Matrix2d::Identity();
  if (hull.size() < 3) return best;
  double best_area = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 edge = hull[(i + 1) % hull.size()] - hull[i];
    const double length = edge.norm();
    if (length == 0.0) continue;
    Eigen::Matrix2d rotation;
    rotation << edge.x() / length, edge.y() / length, -edge.y() / length, edge.x() / length;
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec2& p : hull) {
      const Vec2 q = rotation * p;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const double area = (hi - lo).prod();
    if (area < best_area * (1.0 - 1e-9)) {
      best_area = area;
      best = rotation;
    }
  }
  return best;
}

//! The turn in [0, pi/2) after `aligned` that gives the hull the smallest bounding box of the
//! shape aspect : 1 (sampled every half degree): on a square, a long strip about the diagonal,
//! where a square holds it at nearly twice the density of the strip laid along a side.
double minimum_box_turn(const std::vector<Vec2>& hull, const Eigen::Matrix2d& aligned, double aspect) {
  constexpr int kSamples = 180;
  double best_turn = 0.0, best_side = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kSamples; ++k) {
    const double turn = 0.5 * std::numbers::pi * k / kSamples;
    const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(turn).toRotationMatrix() * aligned;
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec2& p : hull) {
      const Vec2 q = rotation * p;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const double side = std::max(hi.x() - lo.x(), aspect * (hi.y() - lo.y()));
    if (side < best_side * (1.0 - 1e-9)) best_side = side, best_turn = turn;
  }
  return best_turn;
}

ChartFrame make_frame(const Eigen::Matrix2d& linear, const std::vector<Vec2>& points) {
  ChartFrame frame;
  frame.linear = linear;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec2& p : points) {
    const Vec2 q = linear * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  frame.origin = lo;
  frame.extent = hi - lo;
  return frame;
}

}  // namespace

PreparedChart prepare_chart(const ChartUV& chart, int index, ChartScale chart_scale, ChartRotation rotation,
                            int angles, double aspect) {
  PreparedChart prepared;
  prepared.index = index;
  const Mesh& mesh = chart.chart.mesh;
  double uv_area = 0.0, surface = 0.0;
  std::vector<char> used(mesh.num_vertices(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (chart.chart.is_filler(f)) continue;
    prepared.input_faces.push_back(f);
    const Face& face = mesh.faces[f];
    uv_area += std::abs(signed_area(chart.uv[face[0]], chart.uv[face[1]], chart.uv[face[2]]));
    surface += face_area(mesh, f);
    for (int v : face) used[v] = 1;
  }
  // The input faces' corners, each vertex once: the extents and the hull are those of the corners,
  // and the hull sorts its points.
  std::vector<Vec2> points;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (used[v]) points.push_back(chart.uv[v]);
  if (points.empty()) return prepared;
  prepared.outline = chart_outline(chart, prepared.input_faces);
  double scale = 1.0;
  if (chart_scale == ChartScale::Uniform && uv_area > 0.0 && surface > 0.0) {
    scale = std::sqrt(surface / uv_area);
    // A chart whose map nearly collapses its triangles would be blown up without bound by the
    // area ratio. A flattening without stretch is no wider than half the chart's 3D boundary
    // length (a planar disk's diameter is at most half its perimeter): allow twice that. (The 3D
    // bounding box is no bound: a long curled strip, such as a baseball patch, unrolls wider.)
    Vec2 uv_lo = points.front(), uv_hi = points.front();
    for (const Vec2& p : points) {
      uv_lo = uv_lo.cwiseMin(p);
      uv_hi = uv_hi.cwiseMax(p);
    }
    const double uv_extent = (uv_hi - uv_lo).maxCoeff();
    const double perimeter = prepared.outline.boundary_length;
    if (uv_extent > 0.0 && perimeter > 0.0) scale = std::min(scale, perimeter / uv_extent);
  }
  prepared.area = scale * scale * uv_area;
  if (rotation != ChartRotation::Free) {
    prepared.frames.push_back(make_frame(scale * Eigen::Matrix2d::Identity(), points));
    return prepared;
  }
  const std::vector<Vec2> hull = convex_hull(points);
  const Eigen::Matrix2d aligned = minimum_rectangle_rotation(hull);
  prepared.rotated = !aligned.isIdentity();
  prepared.frames.push_back(make_frame(scale * aligned, points));
  for (int k = 1; k < angles; ++k) {
    const Eigen::Matrix2d turn = Eigen::Rotation2Dd(0.5 * std::numbers::pi * k / angles).toRotationMatrix();
    prepared.frames.push_back(make_frame(scale * (turn * aligned), points));
  }
  if (angles > 1 && angles < kMaxBaseAngles) {
    const double turn = minimum_box_turn(hull, aligned, aspect);
    const double step = 0.5 * std::numbers::pi / angles;
    const double offset = std::remainder(turn, step);
    if (std::abs(offset) > kSameTurn) {
      prepared.square_frame = static_cast<int>(prepared.frames.size());
      prepared.frames.push_back(make_frame(scale * (Eigen::Rotation2Dd(turn).toRotationMatrix() * aligned), points));
    }
  }
  return prepared;
}

std::vector<std::uint8_t> rasterize_frame(const ChartUV& chart, const PreparedChart& prepared,
                                          const ChartFrame& frame, double scale, int& width, int& height) {
  width = static_cast<int>(std::floor(frame.extent.x() * scale)) + 1;
  height = static_cast<int>(std::floor(frame.extent.y() * scale)) + 1;
  std::vector<std::uint8_t> cells(static_cast<size_t>(width) * height, 0);
  auto local = [&](int v) { return Vec2((frame.linear * chart.uv[v] - frame.origin) * scale); };
  if (prepared.outline.oriented) {
    std::vector<Vec2> points(chart.uv.size());
    for (size_t v = 0; v < points.size(); ++v) points[v] = local(static_cast<int>(v));
    rasterize_outline(prepared.outline, chart.chart.mesh, points, width, height, cells);
    return cells;
  }
  for (int f : prepared.input_faces) {
    const Face& face = chart.chart.mesh.faces[f];
    rasterize_conservative(local(face[0]), local(face[1]), local(face[2]), width, height,
                           [&](int x, int y) { cells[static_cast<size_t>(y) * width + x] = 1; });
  }
  return cells;
}

}  // namespace fa
