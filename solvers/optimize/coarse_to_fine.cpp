#include "solvers/optimize/coarse_to_fine.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <functional>
#include <limits>
#include <numbers>
#include <tuple>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <unordered_map>

#include "core/errors.hpp"
#include "solvers/unfold/arap.hpp"
#include "solvers/unfold/floater.hpp"

namespace fa {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct CoarseIndex {
  int index = -1;  //!< the coarse vertex
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<CoarseIndex, Kernel>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<VertexBase>>;

// True when the loop turns left (or goes straight) at every vertex.
bool is_convex(const std::vector<Vec2>& uv, const std::vector<int>& loop) {
  const size_t n = loop.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = uv[loop[(i + n - 1) % n]], b = uv[loop[i]], c = uv[loop[(i + 1) % n]];
    if (2.0 * signed_area({a, b, c}) < -1e-12 * (b - a).norm() * (c - b).norm()) return false;
  }
  return true;
}

// Vertices (in `candidates` order) each at least `radius` away in 3D from all taken before it;
// empty if the radius is not positive or is too small for the chart's extent.
std::vector<int> sample_evenly(const std::vector<Vec3>& positions, const std::vector<int>& candidates,
                               double radius) {
  if (!(radius > 0.0) || candidates.empty()) return {};
  Vec3 lo = positions[candidates[0]], hi = lo;
  for (int v : candidates) {
    lo = lo.cwiseMin(positions[v]);
    hi = hi.cwiseMax(positions[v]);
  }
  if (!((hi - lo).maxCoeff() / radius < 1e9)) return {};
  using Cell = Eigen::Matrix<std::int64_t, 3, 1>;
  auto cell_of = [&](const Vec3& p) {
    return Cell(((p - lo) / radius).array().floor().cast<std::int64_t>());
  };
  auto key = [](const Cell& c) { return c.x() * 73856093 ^ c.y() * 19349663 ^ c.z() * 83492791; };
  std::unordered_map<std::int64_t, std::vector<int>> grid;
  std::vector<int> taken;
  for (int v : candidates) {
    const Vec3& p = positions[v];
    const Cell cell = cell_of(p);
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          const auto found = grid.find(key(cell + Cell(dx, dy, dz)));
          if (found == grid.end()) continue;
          for (int w : found->second)
            if ((positions[w] - p).squaredNorm() < radius * radius) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    grid[key(cell)].push_back(v);
    taken.push_back(v);
  }
  return taken;
}

}  // namespace

namespace {

// The coarse chart on `kept` (fine vertices) with `faces` (indices into kept), starting from the
// fine map's restriction.
std::optional<CoarseLevel> make_level(const UnfoldingDomain& fine, const std::vector<int>& kept,
                                      std::vector<Face> faces) {
  if (2 * static_cast<int>(faces.size()) > fine.num_chart_triangles) return std::nullopt;
  Chart coarse_chart;
  Mesh coarse_mesh;
  std::vector<Vec2> coarse_uv;
  for (int v : kept) {
    coarse_mesh.positions.push_back(fine.positions[v]);
    coarse_uv.push_back(fine.uv[v]);
  }
  coarse_mesh.faces = std::move(faces);
  static_cast<TrackedMesh&>(coarse_chart) = TrackedMesh::from_input(std::move(coarse_mesh));
  CoarseLevel level;
  try {
    level.domain =
        make_unfolding_domain(coarse_chart, coarse_uv, fine.scaffold, fine.chart_name + " (coarse level)");
  } catch (const SolverError&) {
    return std::nullopt;
  }
  level.domain.scale = fine.scale;
  level.fine_vertex = kept;
  level.corners.assign(fine.num_chart_vertices, {-1, -1, -1});
  level.weights.assign(fine.num_chart_vertices, {0.0, 0.0, 0.0});
  return level;
}

// Each of `vertices` in the triangle of `triangulation` (of the coarse vertices, in the initial
// map's plane) it lies in, as barycentric coordinates; outside the triangulation (between a coarse
// boundary edge and the chart's boundary), in the triangle on the nearest edge.
void locate(const UnfoldingDomain& fine, const Delaunay& triangulation, const std::vector<int>& vertices,
            CoarseLevel& level) {
  const std::vector<Vec2>& coarse_uv = level.domain.uv;
  Delaunay::Face_handle hint;
  for (int v : vertices) {
    const Delaunay::Point p(fine.uv[v].x(), fine.uv[v].y());
    Delaunay::Face_handle face = triangulation.locate(p, hint);
    hint = face;
    if (triangulation.is_infinite(face)) face = face->neighbor(face->index(triangulation.infinite_vertex()));
    UVTriangle corner;
    for (int k = 0; k < 3; ++k) {
      level.corners[v][k] = face->vertex(k)->info().index;
      corner[k] = coarse_uv[level.corners[v][k]];
    }
    const double area = signed_area(corner);
    for (int k = 0; k < 3; ++k)  // a sliver too thin for doubles: its centroid
      level.weights[v][k] =
          area > 0.0 ? signed_area({fine.uv[v], corner[(k + 1) % 3], corner[(k + 2) % 3]}) / area : 1.0 / 3.0;
  }
}

std::optional<CoarseLevel> delaunay_level(const UnfoldingDomain& fine, const CoarseToFineOptions& options) {
  // The outer boundary first, so that the coarse level's boundary follows the chart's.
  std::vector<char> listed(fine.num_chart_vertices, 0);
  std::vector<int> candidates;
  for (int v : fine.outer_boundary)
    if (!listed[v]) {
      listed[v] = 1;
      candidates.push_back(v);
    }
  for (int v = 0; v < fine.num_chart_vertices; ++v)
    if (fine.movable[v] && !listed[v]) candidates.push_back(v);
  const double radius =
      std::sqrt(options.coarsening * fine.surface_area / static_cast<double>(candidates.size()));
  const std::vector<int> samples = sample_evenly(fine.positions, candidates, radius);

  Delaunay triangulation;
  std::vector<int> sample_of_coarse;  // coarse vertex → fine vertex
  for (int v : samples) {
    const Delaunay::Vertex_handle handle =
        triangulation.insert(Delaunay::Point(fine.uv[v].x(), fine.uv[v].y()));
    if (handle->info().index >= 0) continue;  // the same UV as a vertex taken before: keep that one
    handle->info().index = static_cast<int>(sample_of_coarse.size());
    sample_of_coarse.push_back(v);
  }
  if (triangulation.dimension() < 2) return std::nullopt;
  std::vector<Face> faces;
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end(); ++face)
    faces.push_back({face->vertex(0)->info().index, face->vertex(1)->info().index, face->vertex(2)->info().index});
  std::optional<CoarseLevel> level = make_level(fine, sample_of_coarse, std::move(faces));
  if (!level) return std::nullopt;

  std::vector<int> all;
  for (int v = 0; v < fine.num_chart_vertices; ++v)
    if (fine.movable[v]) all.push_back(v);
  locate(fine, triangulation, all, *level);
  return level;
}

// Every movable vertex of `fine` that is not a coarse one, in the coarse triangle that contains it
// in the initial map (the coarse level's current one, its vertices not moved by the collapses), by
// a uniform grid over the triangles' bounding boxes; where several contain it (on an edge, within
// rounding), the one it is deepest in.
void locate_in_coarse_triangles(const UnfoldingDomain& fine, CoarseLevel& level) {
  const std::vector<Vec2>& coarse_uv = level.domain.uv;
  const int num_triangles = level.domain.num_chart_triangles;
  Vec2 lo = coarse_uv[0], hi = coarse_uv[0];
  for (const Vec2& p : coarse_uv) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const int side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(num_triangles))));
  const Vec2 cell_size = (hi - lo) / side;
  auto cell = [&](const Vec2& p) {
    const auto coordinate = [&](int k) {
      return std::clamp(static_cast<int>((p[k] - lo[k]) / cell_size[k]), 0, side - 1);
    };
    return std::array<int, 2>{coordinate(0), coordinate(1)};
  };
  std::vector<std::vector<int>> grid(side * side);
  for (int t = 0; t < num_triangles; ++t) {
    const Face& f = level.domain.triangles[t];
    const auto first = cell(coarse_uv[f[0]].cwiseMin(coarse_uv[f[1]]).cwiseMin(coarse_uv[f[2]]));
    const auto last = cell(coarse_uv[f[0]].cwiseMax(coarse_uv[f[1]]).cwiseMax(coarse_uv[f[2]]));
    for (int i = first[0]; i <= last[0]; ++i)
      for (int j = first[1]; j <= last[1]; ++j) grid[i * side + j].push_back(t);
  }
  std::vector<char> coarse(fine.num_chart_vertices, 0);
  for (int v : level.fine_vertex) coarse[v] = 1;
  for (int v = 0; v < fine.num_chart_vertices; ++v) {
    if (coarse[v] || !fine.movable[v]) continue;
    const Vec2 p = fine.uv[v];
    const auto [i, j] = cell(p);
    double deepest = -1e-9;  // the smallest barycentric coordinate of the best triangle so far
    for (int t : grid[i * side + j]) {
      const Face& f = level.domain.triangles[t];
      const UVTriangle corner = {coarse_uv[f[0]], coarse_uv[f[1]], coarse_uv[f[2]]};
      const double area = signed_area(corner);
      if (!(area > 0.0)) continue;
      std::array<double, 3> weights;
      for (int k = 0; k < 3; ++k) weights[k] = signed_area({p, corner[(k + 1) % 3], corner[(k + 2) % 3]}) / area;
      const double depth = std::min({weights[0], weights[1], weights[2]});
      if (!(depth > deepest)) continue;
      deepest = depth;
      level.corners[v] = {f[0], f[1], f[2]};
      level.weights[v] = weights;
    }
  }
}

// Half-edge collapses of the chart's own triangles, shortest 3D edge first, each moving a vertex
// onto a neighbour only where that keeps the triangulation a disk (the link condition), flips no
// triangle of the current map and collapses none in 3D; the outer boundary's vertices move only
// along it, the holes' boundaries stay. Stops at a coarsening-th of the vertices or when no
// collapse is left.
std::optional<CoarseLevel> collapse_level(const UnfoldingDomain& fine, const CoarseToFineOptions& options) {
  const int n = fine.num_chart_vertices;
  std::vector<Face> faces(fine.triangles.begin(), fine.triangles.begin() + fine.num_chart_triangles);
  std::vector<char> face_alive(faces.size(), 1);
  std::vector<std::vector<int>> vertex_faces(n);
  for (int t = 0; t < static_cast<int>(faces.size()); ++t)
    for (int v : faces[t]) vertex_faces[v].push_back(t);
  enum : char { kInterior, kOuter, kHole };
  std::vector<char> kind(n, kInterior);
  for (const auto& e : fine.constraint_edges)
    for (int v : e) kind[v] = kHole;
  for (int v : fine.outer_boundary) kind[v] = kOuter;
  int alive = 0;
  for (int v = 0; v < n; ++v) alive += !vertex_faces[v].empty();
  const int target = static_cast<int>(alive / options.coarsening);
  constexpr int kMinOuterVertices = 8;
  int outer_alive = static_cast<int>(fine.outer_boundary.size());

  auto neighbours = [&](int v) {
    std::vector<int> ring;
    for (int t : vertex_faces[v])
      for (int w : faces[t])
        if (w != v) ring.push_back(w);
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    return ring;
  };
  auto shared_faces = [&](int u, int w) {
    std::vector<int> shared;
    for (int t : vertex_faces[u])
      if (std::find(faces[t].begin(), faces[t].end(), w) != faces[t].end()) shared.push_back(t);
    return shared;
  };
  auto can_collapse = [&](int u, int w) {
    if (kind[u] == kHole) return false;
    const std::vector<int> shared = shared_faces(u, w);
    if (shared.empty()) return false;
    if (kind[u] == kOuter && (kind[w] != kOuter || shared.size() != 1)) return false;
    if (kind[u] == kInterior && shared.size() != 2) return false;
    // Link condition: the common neighbours are exactly the shared faces' third corners.
    const std::vector<int> ru = neighbours(u), rw = neighbours(w);
    std::vector<int> common;
    std::set_intersection(ru.begin(), ru.end(), rw.begin(), rw.end(), std::back_inserter(common));
    if (common.size() != shared.size()) return false;
    if (kind[u] == kOuter && outer_alive <= kMinOuterVertices) return false;
    for (int t : vertex_faces[u]) {
      if (std::find(shared.begin(), shared.end(), t) != shared.end()) continue;
      Face f = faces[t];
      for (int& v : f)
        if (v == u) v = w;
      if (!is_robustly_oriented({fine.uv[f[0]], fine.uv[f[1]], fine.uv[f[2]]})) return false;
      if (!((fine.positions[f[1]] - fine.positions[f[0]]).cross(fine.positions[f[2]] - fine.positions[f[0]]).norm() > 0.0))
        return false;
    }
    return true;
  };

  // Vertices do not move, so an edge keeps its length: the queue holds every edge once in each
  // direction, plus the edges a collapse creates; whether a collapse is allowed is checked when it
  // comes up (one that is not then is dropped).
  struct Candidate {
    double length;
    int u, w;
    bool operator>(const Candidate& o) const { return std::tie(length, u, w) > std::tie(o.length, o.u, o.w); }
  };
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>> queue;
  auto push = [&](int u, int w) {
    const double length = (fine.positions[u] - fine.positions[w]).norm();
    queue.push({length, u, w});
    queue.push({length, w, u});
  };
  for (int v = 0; v < n; ++v)
    for (int w : neighbours(v))
      if (v < w) push(v, w);
  while (alive > target && !queue.empty()) {
    const Candidate c = queue.top();
    queue.pop();
    if (vertex_faces[c.u].empty() || vertex_faces[c.w].empty() || !can_collapse(c.u, c.w)) continue;
    const std::vector<int> ring = neighbours(c.u), before = neighbours(c.w);
    for (int t : vertex_faces[c.u]) {
      Face& f = faces[t];
      if (std::find(f.begin(), f.end(), c.w) != f.end()) {
        face_alive[t] = 0;
        for (int v : f)
          if (v != c.u) std::erase(vertex_faces[v], t);
        continue;
      }
      for (int& v : f)
        if (v == c.u) v = c.w;
      vertex_faces[c.w].push_back(t);
    }
    vertex_faces[c.u].clear();
    --alive;
    if (kind[c.u] == kOuter) --outer_alive;
    for (int r : ring)
      if (r != c.w && !std::binary_search(before.begin(), before.end(), r)) push(c.w, r);
  }

  std::vector<int> coarse_of(n, -1), kept;
  for (int v = 0; v < n; ++v)
    if (!vertex_faces[v].empty()) {
      coarse_of[v] = static_cast<int>(kept.size());
      kept.push_back(v);
    }
  std::vector<Face> coarse_faces;
  for (size_t t = 0; t < faces.size(); ++t)
    if (face_alive[t]) coarse_faces.push_back({coarse_of[faces[t][0]], coarse_of[faces[t][1]], coarse_of[faces[t][2]]});
  std::optional<CoarseLevel> level = make_level(fine, kept, std::move(coarse_faces));
  if (level) locate_in_coarse_triangles(fine, *level);
  if (level && !fine.filler_only_vertices.empty()) {
    // The filler-only vertices, in the holes the coarse chart leaves, by a triangulation of the
    // coarse vertices that covers the holes (their boundaries are all kept).
    Delaunay triangulation;
    for (size_t c = 0; c < kept.size(); ++c)
      triangulation.insert(Delaunay::Point(fine.uv[kept[c]].x(), fine.uv[kept[c]].y()))->info().index =
          static_cast<int>(c);
    locate(fine, triangulation, fine.filler_only_vertices, *level);
  }
  return level;
}

}  // namespace

std::optional<CoarseLevel> make_coarse_level(const UnfoldingDomain& fine,
                                             const CoarseToFineOptions& options) {
  if (options.min_triangles <= 0 || fine.num_chart_triangles < options.min_triangles ||
      !fine.scaffold.enabled)
    return std::nullopt;
  if (!is_convex(fine.uv, fine.outer_boundary)) return std::nullopt;
  return options.level == CoarseLevelKind::EdgeCollapse ? collapse_level(fine, options) : delaunay_level(fine, options);
}

namespace {

// Mean value coordinates (Floater 2003) of a vertex over its triangles, from the angle each
// triangle has at the vertex: tan(α/2) / |edge| to both other corners. Positive for any angles
// in (0, π); with the triangles well oriented in the plane they are taken from and closing
// around the vertex, they reproduce its position.
// The largest angle at a vertex for which its mean value weights are used: near π they give
// almost all weight to the two ends of that angle and put the vertex on the segment between them,
// collapsing its other triangles to within rounding.
constexpr double kMaxMeanValueAngle = 0.9 * std::numbers::pi;

double angle_between(const auto& a, const auto& b) {
  return std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0));
}

bool has_obtuse_corner(const UVTriangle& uv) {
  for (int k = 0; k < 3; ++k)
    if (angle_between(uv[(k + 1) % 3] - uv[k], uv[(k + 2) % 3] - uv[k]) > kMaxMeanValueAngle) return true;
  return false;
}

// v's two other corners in f, counter-clockwise: the edge of v's link that f holds.
std::array<int, 2> link_edge(const Face& f, int v) {
  const int k = corner_of(f, v);
  return {f[(k + 1) % 3], f[(k + 2) % 3]};
}

// Appends the mean value weights of v among the link edges of `triangles` (triangles of v),
// measured at `points` (the 3D positions or the UVs); false (and appends nothing) if an angle at
// the vertex exceeds kMaxMeanValueAngle.
template <class Triangles, class Point>
bool add_mean_value_weights(const UnfoldingDomain& domain, int v, const Triangles& triangles,
                            const std::vector<Point>& points, std::vector<std::pair<int, double>>& weights) {
  const size_t before = weights.size();
  for (int t : triangles) {
    const auto [a, b] = link_edge(domain.triangles[t], v);
    const Point ea = points[a] - points[v], eb = points[b] - points[v];
    const double ra = ea.norm(), rb = eb.norm();
    const double angle = angle_between(ea, eb);
    if (!(angle <= kMaxMeanValueAngle)) {
      weights.resize(before);
      return false;
    }
    const double half_tan = std::tan(0.5 * angle);
    weights.emplace_back(a, half_tan / ra);
    weights.emplace_back(b, half_tan / rb);
  }
  return true;
}

// solve_convex_combinations with weights that need not sum to 1: each row divided by its sum.
bool solve_weighted_combinations(std::vector<Vec2>& uv, const std::vector<int>& unknown, int num_unknowns,
                                 const std::function<void(int, std::vector<std::pair<int, double>>&)>& row_weights) {
  return solve_convex_combinations(uv, unknown, num_unknowns, [&](int v, std::vector<std::pair<int, double>>& weights) {
    row_weights(v, weights);
    double total = 0.0;
    for (const auto& [w, weight] : weights) total += weight;
    for (auto& [w, weight] : weights) weight /= total;
  });
}

UVTriangle uv_triangle(const UnfoldingDomain& domain, int t) {
  const Face& f = domain.triangles[t];
  return {domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]};
}

// The point at t of the centripetal Catmull-Rom segment from p[1] to p[2] (Barry and Goldman's
// evaluation): a curve through the sampled boundary vertices that bends with the polygon they
// form and, unlike other parametrizations of Catmull-Rom, neither cusps nor crosses itself within
// a segment.
Vec2 centripetal_catmull_rom(const std::array<Vec2, 4>& p, double s) {
  std::array<double, 4> knot{0.0, 0.0, 0.0, 0.0};
  for (int k = 1; k < 4; ++k) knot[k] = knot[k - 1] + std::sqrt((p[k] - p[k - 1]).norm());
  if (!(knot[1] > knot[0] && knot[2] > knot[1] && knot[3] > knot[2])) return (1.0 - s) * p[1] + s * p[2];
  const double t = knot[1] + s * (knot[2] - knot[1]);
  auto lerp = [&](const Vec2& a, const Vec2& b, double ta, double tb) {
    return ((tb - t) * a + (t - ta) * b) / (tb - ta);
  };
  const Vec2 a1 = lerp(p[0], p[1], knot[0], knot[1]), a2 = lerp(p[1], p[2], knot[1], knot[2]),
             a3 = lerp(p[2], p[3], knot[2], knot[3]);
  const Vec2 b1 = lerp(a1, a2, knot[0], knot[2]), b2 = lerp(a2, a3, knot[1], knot[3]);
  return lerp(b1, b2, knot[1], knot[2]);
}

// The outer boundary's vertices that are not fixed, between the fixed ones, on the centripetal
// Catmull-Rom curve through them, spaced by 3D arc length: not on the straight coarse edges,
// whose collinear points would make scaffold triangles of zero width (each a contact that stops
// every step), and not by their barycentric coordinates, which in the thin coarse triangles along
// Floater's circle extrapolate them far out. False if no boundary vertex is fixed.
bool spread_along_boundary(UnfoldingDomain& fine, std::vector<char>& fixed) {
  const std::vector<int>& loop = fine.outer_boundary;
  const int m = static_cast<int>(loop.size());
  std::vector<int> samples;  // positions in the loop
  for (int i = 0; i < m; ++i)
    if (fixed[loop[i]]) samples.push_back(i);
  const int count = static_cast<int>(samples.size());
  if (count == 0) return false;
  for (int q = 0; q < count; ++q) {
    const int i = samples[q], j = q + 1 < count ? samples[q + 1] : samples[0] + m;
    std::array<Vec2, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = fine.uv[loop[samples[(q + k - 1 + count) % count]]];
    std::vector<double> arc{0.0};
    for (int k = i; k < j; ++k)
      arc.push_back(arc.back() + (fine.positions[loop[(k + 1) % m]] - fine.positions[loop[k % m]]).norm());
    for (int k = i + 1; k < j; ++k) {
      const double s = arc.back() > 0.0 ? arc[k - i] / arc.back() : 0.5;
      fine.uv[loop[k % m]] = count >= 3 ? centripetal_catmull_rom(p, s) : (1.0 - s) * p[1] + s * p[2];
      fixed[loop[k % m]] = 1;
    }
  }
  return true;
}

// Gives every chart triangle with two boundary edges (an ear: its tip is in no other chart
// triangle) its 3D shape over its third edge. On a stretch of the boundary curve that bends
// inwards the tip would lie inside that edge, the ear flipped, and the scaffold, built from the
// boundary polygon, would fill the notch with a triangle on the ear's own three corners, which
// no convex-combination map can open again.
void shape_ears(UnfoldingDomain& fine) {
  std::vector<int> chart_triangles(fine.num_chart_vertices, 0);
  for (int t = 0; t < fine.num_chart_triangles; ++t)
    for (int v : fine.triangles[t]) ++chart_triangles[v];
  for (int t = 0; t < fine.num_chart_triangles; ++t) {
    const Face& f = fine.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int tip = f[k], a = f[(k + 2) % 3], c = f[(k + 1) % 3];  // (a, tip, c) counter-clockwise
      if (chart_triangles[tip] != 1 || !fine.movable[tip]) continue;
      const Vec3 along = fine.positions[c] - fine.positions[a], out = fine.positions[tip] - fine.positions[a];
      const double length = along.norm();
      const Vec2 d = fine.uv[c] - fine.uv[a];
      if (!(length > 0.0) || !(d.norm() > 0.0)) continue;
      const double u = out.dot(along) / (length * length), h = out.cross(along).norm() / (length * length);
      fine.uv[tip] = fine.uv[a] + u * d + h * Vec2(d.y(), -d.x());
    }
  }
}

// The sampled vertices at the coarse optimum, the outer boundary's other vertices spread between
// the sampled ones by 3D arc length, the holes' boundaries and the filler-only vertices where
// their coarse triangle puts them, with `kind` Affine every other vertex that has a coarse
// triangle too, and the rest the convex combination of its neighbours with mean value weights of
// its 3D one-ring.
bool interpolate_between_samples(const CoarseLevel& coarse, ProlongationKind kind, UnfoldingDomain& fine) {
  const int n = fine.num_chart_vertices;
  std::vector<char> fixed(n, 0);
  for (size_t c = 0; c < coarse.fine_vertex.size(); ++c) {
    fine.uv[coarse.fine_vertex[c]] = coarse.domain.uv[c];
    fixed[coarse.fine_vertex[c]] = 1;
  }
  if (!spread_along_boundary(fine, fixed)) return false;
  shape_ears(fine);
  auto barycentric = [&](int v) {
    if (fixed[v] || coarse.corners[v][0] < 0) return;
    Vec2 p = Vec2::Zero();
    for (int k = 0; k < 3; ++k) p += coarse.weights[v][k] * coarse.domain.uv[coarse.corners[v][k]];
    fine.uv[v] = p;
    fixed[v] = 1;
  };
  for (const auto& e : fine.constraint_edges)
    for (int v : e) barycentric(v);
  for (int v : fine.filler_only_vertices) barycentric(v);
  if (kind == ProlongationKind::Affine)
    for (int v = 0; v < n; ++v) barycentric(v);

  std::vector<int> unknown(fine.uv.size(), -1);
  int num_unknowns = 0;
  for (int v = 0; v < n; ++v)
    // Not a vertex in no triangle, which has no weights and made the solve fail (a filler-only
    // vertex the scaffold has dropped; armadillo_86k's charts 11 and 12 started from Floater).
    if (!fixed[v] && fine.movable[v] && fine.vertex_triangles.row_size(v) > 0) unknown[v] = num_unknowns++;
  return solve_weighted_combinations(fine.uv, unknown, num_unknowns, [&](int v, auto& weights) {
    std::vector<int> chart_triangles;
    for (int t : fine.vertex_triangles.row(v))
      if (fine.is_chart_triangle(t)) chart_triangles.push_back(t);
    if (add_mean_value_weights(fine, v, chart_triangles, fine.positions, weights)) return;
    for (int t : chart_triangles) {  // Tutte's, where a 3D angle is nearly flat (a sliver)
      const auto [a, b] = link_edge(fine.triangles[t], v);
      weights.emplace_back(a, 1.0);
      weights.emplace_back(b, 1.0);
    }
  });
}

}  // namespace

bool repair_flips(UnfoldingDomain& domain, int rings) {
  const int n = static_cast<int>(domain.uv.size());
  std::vector<char> broken(n, 0);
  bool any = false;
  for (int t = 0; t < static_cast<int>(domain.triangles.size()); ++t)
    if (!is_robustly_oriented(uv_triangle(domain, t)) || has_obtuse_corner(uv_triangle(domain, t))) {
      any = true;
      for (int v : domain.triangles[t]) broken[v] = 1;
    }
  if (!any) return true;
  // Tutte's theorem needs a triangulated disk; a scaffold built over a flipped chart triangle at
  // the boundary can share an edge with two chart triangles.
  {
    std::vector<std::pair<int, int>> edges;
    for (const Face& f : domain.triangles)
      for (int k = 0; k < 3; ++k) edges.emplace_back(std::minmax(f[k], f[(k + 1) % 3]));
    std::sort(edges.begin(), edges.end());
    for (size_t i = 0; i + 2 < edges.size(); ++i)
      if (edges[i] == edges[i + 2]) return false;
  }
  for (int r = 0; r < rings; ++r) {
    std::vector<char> grown = broken;
    for (int v = 0; v < n; ++v)
      if (broken[v])
        for (int t : domain.vertex_triangles.row(v))
          for (int w : domain.triangles[t]) grown[w] = 1;
    broken = std::move(grown);
  }
  std::vector<int> unknown(n, -1);
  int num_unknowns = 0;
  for (int v = 0; v < n; ++v)
    if (domain.movable[v] && domain.vertex_triangles.row_size(v) > 0) unknown[v] = num_unknowns++;
  const bool solved = solve_weighted_combinations(domain.uv, unknown, num_unknowns, [&](int v, auto& weights) {
    const auto row = domain.vertex_triangles.row(v);
    if (!broken[v] && add_mean_value_weights(domain, v, row, domain.uv, weights)) return;  // its own position back
    bool inside_chart = v < domain.num_chart_vertices;
    for (int t : row) inside_chart = inside_chart && domain.is_chart_triangle(t);
    if (inside_chart && add_mean_value_weights(domain, v, row, domain.positions, weights)) return;  // the surface's shape
    for (int t : row) {  // Tutte's
      const auto [a, b] = link_edge(domain.triangles[t], v);
      weights.emplace_back(a, 1.0);
      weights.emplace_back(b, 1.0);
    }
  });
  return solved && domain_is_embedded(domain);
}

bool relax_inside_by_arap(UnfoldingDomain& domain, const UnfoldingObjective& objective, int iterations,
                          int repair_rings) {
  if (iterations <= 0) return false;
  const double before = objective.total();
  if (!std::isfinite(before)) return false;
  Mesh chart;
  chart.positions = domain.positions;
  chart.faces.assign(domain.triangles.begin(), domain.triangles.begin() + domain.num_chart_triangles);
  std::vector<char> held(domain.num_chart_vertices, 0);
  for (int v : domain.outer_boundary) held[v] = 1;
  for (const auto& e : domain.constraint_edges)
    for (int v : e)
      if (v < domain.num_chart_vertices) held[v] = 1;
  for (int v = 0; v < domain.num_chart_vertices; ++v)
    if (!domain.movable[v]) held[v] = 1;
  const std::vector<Vec2> original = domain.uv;
  std::vector<Vec2> relaxed(original.begin(), original.begin() + domain.num_chart_vertices);
  bool lower = false;
  try {
    relaxed = arap_parameterization(chart, std::move(relaxed), ArapOptions{iterations}, domain.chart_name, held);
    std::copy(relaxed.begin(), relaxed.end(), domain.uv.begin());
    lower = repair_flips(domain, repair_rings) && objective.total() < before;
  } catch (const SolverError&) {
  }
  if (!lower) domain.uv = original;
  retriangulate_scaffold(domain);
  return lower;
}

namespace {

// The kernel of v's link: the convex polygon where v makes each of its triangles positively
// oriented, clipped from the link's bounding box (Sutherland-Hodgman); empty when there is none.
std::vector<Vec2> link_kernel(const UnfoldingDomain& domain, int v) {
  const auto row = domain.vertex_triangles.row(v);
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int t : row)
    for (int w : domain.triangles[t])
      if (w != v) {
        lo = lo.cwiseMin(domain.uv[w]);
        hi = hi.cwiseMax(domain.uv[w]);
      }
  std::vector<Vec2> polygon{lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, clipped;
  for (int t : row) {
    const auto [first, second] = link_edge(domain.triangles[t], v);
    const Vec2 a = domain.uv[first], edge = domain.uv[second] - a;
    auto left_of_edge = [&](const Vec2& p) { return edge.x() * (p - a).y() - edge.y() * (p - a).x(); };
    clipped.clear();
    for (size_t i = 0; i < polygon.size(); ++i) {
      const Vec2 &p = polygon[i], &q = polygon[(i + 1) % polygon.size()];
      const double sp = left_of_edge(p), sq = left_of_edge(q);
      if (sp > 0.0) clipped.push_back(p);
      if ((sp > 0.0) != (sq > 0.0)) clipped.push_back(p + (sp / (sp - sq)) * (q - p));
    }
    polygon.swap(clipped);
    if (polygon.size() < 3) return {};
  }
  return polygon;
}

bool triangles_around_are_robust(const UnfoldingDomain& domain, int v) {
  for (int t : domain.vertex_triangles.row(v))
    if (!is_robustly_oriented(uv_triangle(domain, t))) return false;
  return true;
}

// Σ 3D area · density of the chart triangles around v with the layout scaled by `scale`; +inf if
// a triangle around v is not robustly oriented.
double energy_around(const UnfoldingDomain& domain, const StretchMetric& metric, double scale, int v) {
  double energy = 0.0;
  for (int t : domain.vertex_triangles.row(v)) {
    const UVTriangle uv = uv_triangle(domain, t);
    if (!is_robustly_oriented(uv)) return std::numeric_limits<double>::infinity();
    if (domain.is_chart_triangle(t) && domain.surface[t].area > 0.0)
      energy += domain.surface[t].area * metric.energy(domain.surface[t], {scale * uv[0], scale * uv[1], scale * uv[2]});
  }
  return energy;
}

// Where the mean value weights of v's 3D one-ring put it among its neighbours' current positions;
// `otherwise` for a vertex with scaffold triangles or a nearly flat 3D angle.
Vec2 mean_value_position(const UnfoldingDomain& domain, int v, const Vec2& otherwise) {
  const auto row = domain.vertex_triangles.row(v);
  if (v >= domain.num_chart_vertices) return otherwise;
  for (int t : row)
    if (!domain.is_chart_triangle(t)) return otherwise;
  std::vector<std::pair<int, double>> weights;
  if (!add_mean_value_weights(domain, v, row, domain.positions, weights)) return otherwise;
  Vec2 sum = Vec2::Zero();
  double total = 0.0;
  for (const auto& [w, weight] : weights) {
    sum += weight * domain.uv[w];
    total += weight;
  }
  return sum / total;
}

// Rounds of untangle() in prolong: on kitten_106k's charts the flips of the affine prolongation
// are mended within a few; each round costs only the vertices near the flips.
constexpr int kUntangleRounds = 50;

}  // namespace

bool untangle(UnfoldingDomain& domain, const StretchMetric& metric, int rounds) {
  const int n = static_cast<int>(domain.uv.size());
  double uv_area = 0.0;
  for (int t = 0; t < domain.num_chart_triangles; ++t) uv_area += signed_area(uv_triangle(domain, t));
  const double scale = uv_area > 0.0 ? std::sqrt(domain.surface_area / uv_area) : 1.0;
  std::vector<char> active(n, 0);
  for (int round = 0; round < rounds; ++round) {
    bool any = false;
    for (int t = 0; t < static_cast<int>(domain.triangles.size()); ++t)
      if (!is_robustly_oriented(uv_triangle(domain, t))) {
        any = true;
        for (int v : domain.triangles[t]) active[v] = 1;
      }
    if (!any) return domain_is_embedded(domain);
    std::vector<char> joining(n, 0);
    auto bring_in_neighbours = [&](int v) {
      for (int t : domain.vertex_triangles.row(v))
        for (int w : domain.triangles[t]) joining[w] = 1;
    };
    for (int v = 0; v < n; ++v) {
      if (!active[v] || !domain.movable[v]) continue;
      const bool sound = triangles_around_are_robust(domain, v);
      const std::vector<Vec2> kernel = link_kernel(domain, v);
      if (kernel.empty()) {
        bring_in_neighbours(v);
        continue;
      }
      Vec2 centre = Vec2::Zero();
      for (const Vec2& p : kernel) centre += p;
      centre /= static_cast<double>(kernel.size());
      const Vec2 target = mean_value_position(domain, v, centre), old = domain.uv[v];
      std::vector<Vec2> candidates;  // from the target towards the kernel's centre
      for (double s = 1.0; s > 1e-3; s *= 0.5) candidates.push_back(centre + s * (target - centre));
      if (sound) {
        // The first candidate that keeps its triangles sound, which opens its neighbours' kernels;
        // otherwise where it was.
        for (const Vec2& p : candidates) {
          domain.uv[v] = p;
          if (triangles_around_are_robust(domain, v)) break;
          domain.uv[v] = old;
        }
        continue;
      }
      candidates.push_back(centre);
      // The candidate of least energy: the first robust one from the target can leave a triangle
      // compressed a million-fold, which the local sweeps and Newton's flip-bounded steps then take
      // many steps to open.
      double least = std::numeric_limits<double>::infinity();
      Vec2 best = old;
      for (const Vec2& p : candidates) {
        domain.uv[v] = p;
        const double energy = energy_around(domain, metric, scale, v);
        if (energy < least) {
          least = energy;
          best = p;
        }
      }
      domain.uv[v] = best;
      if (!(least < std::numeric_limits<double>::infinity())) bring_in_neighbours(v);
    }
    for (int v = 0; v < n; ++v) active[v] = active[v] || joining[v];
  }
  return false;
}

bool prolong(const CoarseLevel& coarse, UnfoldingDomain& fine, const StretchMetric& metric,
             const CoarseToFineOptions& options) {
  if (!interpolate_between_samples(coarse, options.prolongation, fine)) return false;
  try {
    retriangulate_scaffold(fine);  // throws if the boundary crosses itself
  } catch (const SolverError&) {
    return false;
  }
  const bool mended = options.prolongation == ProlongationKind::Affine ? untangle(fine, metric, kUntangleRounds)
                                                                       : repair_flips(fine, options.repair_rings);
  if (!mended) return false;
  retriangulate_scaffold(fine);
  return true;
}

}  // namespace fa
