// The coarse level of the coarse-to-fine start (coarse_to_fine.hpp): half-edge collapses of the
// chart's own triangles, or evenly sampled vertices triangulated by Delaunay, and where each fine
// vertex lies in it.
#include "solvers/optimize/coarse_to_fine.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <tuple>
#include <unordered_map>

#include "core/errors.hpp"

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
  // The coarse chart has no filler, so where the fine one has holes it has several boundary loops
  // and make_unfolding_domain cannot tell the outer one: it is the fine outer boundary's kept
  // vertices, which collapse only along it. Without it the coarse level could have no level of
  // its own (kitten x16's 557k-triangle chart: its 55k-triangle level took 12 s from the initial
  // map's restriction).
  if (level.domain.outer_boundary.empty()) {
    std::vector<int> coarse_index(fine.uv.size(), -1);
    for (size_t c = 0; c < kept.size(); ++c) coarse_index[kept[c]] = static_cast<int>(c);
    for (int v : fine.outer_boundary)
      if (coarse_index[v] >= 0) level.domain.outer_boundary.push_back(coarse_index[v]);
  }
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
}  // namespace fa
