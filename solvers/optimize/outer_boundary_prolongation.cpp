#include "solvers/optimize/outer_boundary_prolongation.hpp"

#include <array>
#include <cmath>

#include "solvers/optimize/coarse_to_fine.hpp"
#include "solvers/unfold/embedding_check.hpp"

namespace fa {
namespace {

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

// A boundary vertex between two fixed ones: its place on the curve and on the chord.
struct Spread {
  int vertex;
  int stretch;  //!< index of the fixed vertex the stretch starts at, among the fixed ones
  Vec2 curve, chord;
};

// The loop's vertices that are not fixed, between the fixed ones, on the centripetal Catmull-Rom
// curve through them spaced by 3D arc length (not on the straight coarse edges, whose collinear
// points would make scaffold triangles of zero width, each a contact that stops every step; and
// not by their barycentric coordinates, which in the thin coarse triangles along Floater's circle
// extrapolate them far out). Also fills stretch_of (per loop position, the stretch its edge to the
// next position lies in).
std::vector<Spread> spread_between_fixed(const UnfoldingDomain& fine, const std::vector<char>& fixed,
                                         std::vector<int>& stretch_of) {
  const std::vector<int>& loop = fine.outer_boundary;
  const int m = static_cast<int>(loop.size());
  std::vector<int> samples;  // positions in the loop
  for (int i = 0; i < m; ++i)
    if (fixed[loop[i]]) samples.push_back(i);
  const int count = static_cast<int>(samples.size());
  std::vector<Spread> spread;
  stretch_of.assign(m, 0);
  for (int q = 0; q < count; ++q) {
    const int i = samples[q], j = q + 1 < count ? samples[q + 1] : samples[0] + m;
    std::array<Vec2, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = fine.uv[loop[samples[(q + k - 1 + count) % count]]];
    std::vector<double> arc{0.0};
    for (int k = i; k < j; ++k) {
      stretch_of[k % m] = q;
      arc.push_back(arc.back() + (fine.positions[loop[(k + 1) % m]] - fine.positions[loop[k % m]]).norm());
    }
    for (int k = i + 1; k < j; ++k) {
      const double s = arc.back() > 0.0 ? arc[k - i] / arc.back() : 0.5;
      const Vec2 chord = (1.0 - s) * p[1] + s * p[2];
      spread.push_back({loop[k % m], q, count >= 3 ? centripetal_catmull_rom(p, s) : chord, chord});
    }
  }
  return spread;
}

}  // namespace

bool place_outer_boundary(UnfoldingDomain& fine, std::vector<char>& fixed, int max_halvings) {
  const std::vector<int>& loop = fine.outer_boundary;
  const int m = static_cast<int>(loop.size());
  bool any_fixed = false;
  for (int v : loop) any_fixed = any_fixed || fixed[v];
  if (!any_fixed) return false;
  std::vector<int> stretch_of;
  const std::vector<Spread> spread = spread_between_fixed(fine, fixed, stretch_of);
  std::vector<std::array<int, 2>> edges(m);
  for (int i = 0; i < m; ++i) edges[i] = {loop[i], loop[(i + 1) % m]};
  std::vector<int> halvings(m, 0);  // per stretch; 0 everywhere is the full curve
  for (int round = 0;; ++round) {
    for (const Spread& s : spread) {
      const int h = halvings[s.stretch];
      fine.uv[s.vertex] =
          h == 0 ? s.curve : s.chord + (h >= max_halvings ? 0.0 : std::ldexp(1.0, -h)) * (s.curve - s.chord);
    }
    shape_ears(fine);  // an ear that would cross keeps its place on the curve
    if (max_halvings <= 0) break;
    const std::vector<std::array<int, 2>> crossings = crossing_segment_pairs(fine.uv, edges);
    if (crossings.empty()) break;
    if (round == max_halvings) return false;
    std::vector<char> damped(m, 0);
    for (const auto& pair : crossings)
      for (int i : pair) damped[stretch_of[i]] = 1;
    for (int q = 0; q < m; ++q) halvings[q] += damped[q];
  }
  for (const Spread& s : spread) fixed[s.vertex] = 1;
  return true;
}

}  // namespace fa
