// Carrying the coarse optimum over to the fine chart (coarse_to_fine.hpp): the mean-value and
// affine prolongations, and the repairs of the map they give (repair_flips, untangle, the ARAP
// relaxation of the inside).
#include "solvers/optimize/coarse_to_fine.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "core/errors.hpp"
#include "solvers/optimize/patch_untangling.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/arap.hpp"
#include "solvers/unfold/floater.hpp"

namespace fa {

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
// Floater's circle extrapolate them far out. Where the curve makes the boundary cross itself (it
// overshoots at a sharp turn of the coarse polygon), the stretches whose edges cross are bent back
// halfway to their chords, round after round, and in the last round laid on them: the coarse
// polygon is simple, so its chords never cross. False if no boundary vertex is fixed.
bool spread_along_boundary(UnfoldingDomain& fine, std::vector<char>& fixed) {
  const std::vector<int>& loop = fine.outer_boundary;
  const int m = static_cast<int>(loop.size());
  std::vector<int> samples;  // positions in the loop
  for (int i = 0; i < m; ++i)
    if (fixed[loop[i]]) samples.push_back(i);
  const int count = static_cast<int>(samples.size());
  if (count == 0) return false;
  // The vertices between samples q and q + 1 at `bend` of the way from the chord to the curve.
  auto place = [&](int q, double bend) {
    const int i = samples[q], j = q + 1 < count ? samples[q + 1] : samples[0] + m;
    std::array<Vec2, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = fine.uv[loop[samples[(q + k - 1 + count) % count]]];
    std::vector<double> arc{0.0};
    for (int k = i; k < j; ++k)
      arc.push_back(arc.back() + (fine.positions[loop[(k + 1) % m]] - fine.positions[loop[k % m]]).norm());
    for (int k = i + 1; k < j; ++k) {
      const double s = arc.back() > 0.0 ? arc[k - i] / arc.back() : 0.5;
      const Vec2 chord = (1.0 - s) * p[1] + s * p[2];
      if (count < 3)
        fine.uv[loop[k % m]] = chord;
      else if (bend == 1.0)
        fine.uv[loop[k % m]] = centripetal_catmull_rom(p, s);  // exactly, not chord + (curve − chord)
      else
        fine.uv[loop[k % m]] = chord + bend * (centripetal_catmull_rom(p, s) - chord);
      fixed[loop[k % m]] = 1;
    }
  };
  std::vector<double> bend(count, 1.0);
  for (int q = 0; q < count; ++q) place(q, bend[q]);
  std::vector<std::array<int, 2>> edges(m);
  std::vector<int> stretch(m);  // the stretch between samples that each edge lies in
  for (int k = 0, q = count - 1; k < m; ++k) {
    if (q + 1 < count && samples[q + 1] == k) ++q;
    if (q == count - 1 && samples[0] == k) q = 0;
    edges[k] = {loop[k], loop[(k + 1) % m]};
    stretch[k] = q;
  }
  constexpr int kBendRounds = 8;
  for (int round = 0; round <= kBendRounds; ++round) {
    const std::vector<std::array<int, 2>> crossing = crossing_segment_pairs(fine.uv, edges);
    if (crossing.empty()) break;
    std::vector<char> bent(count, 0);
    for (const auto& pair : crossing)
      for (int e : pair) {
        const int q = stretch[e];
        if (bent[q]) continue;
        bent[q] = 1;
        bend[q] = round < kBendRounds ? 0.5 * bend[q] : 0.0;
        place(q, bend[q]);
      }
  }
  return true;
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

void shape_ears(UnfoldingDomain& fine) {
  std::vector<int> chart_triangles(fine.num_chart_vertices, 0);
  for (int t = 0; t < fine.num_chart_triangles; ++t)
    for (int v : fine.triangles[t]) ++chart_triangles[v];
  std::vector<std::pair<int, Vec2>> moved;  // tip and its place before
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
      moved.emplace_back(tip, fine.uv[tip]);
      fine.uv[tip] = fine.uv[a] + u * d + h * Vec2(d.y(), -d.x());
    }
  }
  if (moved.empty()) return;
  std::vector<char> is_tip(fine.num_chart_vertices, 0);
  for (const auto& [tip, before] : moved) is_tip[tip] = 1;
  // Each round puts back the tips of the edges that cross; a crossing without a tip is left to
  // the scaffold's check, which rejects the prolongation.
  for (bool restored = true; restored;) {
    restored = false;
    std::vector<char> crossing(fine.num_chart_vertices, 0);
    for (const auto& pair : crossing_segment_pairs(fine.uv, fine.constraint_edges))
      for (int e : pair)
        for (int v : fine.constraint_edges[e]) crossing[v] = 1;
    for (const auto& [tip, before] : moved)
      if (crossing[tip] && is_tip[tip]) {
        fine.uv[tip] = before;
        is_tip[tip] = 0;
        restored = true;
      }
  }
}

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
  // Where untangle() leaves folds whose corners all have empty kernels, a patch around them moves
  // at once (solvers/optimize/patch_untangling.hpp). Where that fails too, the corners of the
  // flipped triangles alone are placed anew (repair_flips without rings; the other vertices keep
  // their mean value coordinates, so the affine map's shape): the mean-value prolongation the
  // caller falls back to otherwise starts a large chart far from its optimum (kitten x16's
  // 408k-triangle chart: 108 full iterations, 209 s, against 5 capped ones from the repaired
  // affine map). With two rings that chart started 35948 times above its coarse optimum.
  const bool mended =
      options.prolongation == ProlongationKind::Affine
          ? untangle(fine, metric, kUntangleRounds) || untangle_patches(fine) || repair_flips(fine, 0)
          : repair_flips(fine, options.repair_rings);
  if (!mended) return false;
  retriangulate_scaffold(fine);
  return true;
}

}  // namespace fa
