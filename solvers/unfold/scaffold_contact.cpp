#include "solvers/unfold/scaffold_contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "metrics/stretch_metric.hpp"
#include "solvers/optimize/projected_newton.hpp"

namespace fa {
namespace {

// A corner c near the edge (a, b) opposite it: c moves away from the edge along `normal`, and
// the edge's point nearest c is (1 − s)·a + s·b.
struct Contact {
  int a = -1, b = -1, c = -1;
  double s = 0.0;
  Vec2 normal = Vec2::Zero();
  double gap = 0.0;
};

}  // namespace

int limit_contact_closing(const UnfoldingDomain& domain, const ContactOptions& options,
                          std::vector<double>& direction) {
  std::vector<char> on_boundary(domain.uv.size(), 0);
  for (const auto& e : domain.constraint_edges) on_boundary[e[0]] = on_boundary[e[1]] = 1;
  for (int v : domain.filler_only_vertices) on_boundary[v] = 0;
  std::vector<Contact> contacts;
  for (int t = domain.num_chart_triangles; t < static_cast<int>(domain.triangles.size()); ++t) {
    const Face& f = domain.triangles[t];
    if (!on_boundary[f[0]] || !on_boundary[f[1]] || !on_boundary[f[2]]) continue;
    const UVTriangle uv{domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]};
    if (!(thinness(uv) < options.max_thinness)) continue;
    const int longest = longest_edge(uv);
    Contact contact{f[longest], f[(longest + 1) % 3], f[(longest + 2) % 3]};
    const Vec2 a = domain.uv[contact.a], edge = domain.uv[contact.b] - a;
    const double length = edge.norm();
    contact.normal = Vec2(-edge.y(), edge.x()) / length;  // counter-clockwise: c lies on this side
    contact.gap = 2.0 * signed_area(uv) / length;
    contact.s = std::clamp((domain.uv[contact.c] - a).dot(edge) / (length * length), 0.0, 1.0);
    contacts.push_back(contact);
  }
  auto velocity = [&](int v) { return Vec2(direction[2 * v], direction[2 * v + 1]); };
  int changed = 0;
  std::vector<char> counted(contacts.size(), 0);
  for (int pass = 0; pass < 4; ++pass) {
    bool any = false;
    for (size_t k = 0; k < contacts.size(); ++k) {
      const Contact& q = contacts[k];
      const std::array<int, 3> corner = {q.c, q.a, q.b};
      std::array<double, 3> weight = {1.0, -(1.0 - q.s), -q.s};
      for (int i = 0; i < 3; ++i)
        if (!domain.movable[corner[i]]) weight[i] = 0.0;
      double speed = 0.0, norm2 = 0.0;
      for (int i = 0; i < 3; ++i) {
        speed += weight[i] * q.normal.dot(velocity(corner[i]));
        norm2 += weight[i] * weight[i];
      }
      const double excess = -options.max_closing * q.gap - speed;  // > 0: closing too fast
      if (!(excess > 1e-12 * q.gap) || norm2 == 0.0) continue;
      for (int i = 0; i < 3; ++i) {
        direction[2 * corner[i]] += excess * weight[i] / norm2 * q.normal.x();
        direction[2 * corner[i] + 1] += excess * weight[i] / norm2 * q.normal.y();
      }
      any = true;
      if (!counted[k]) counted[k] = 1, ++changed;
    }
    if (!any) break;
  }
  return changed;
}

int slide_through_scaffold(UnfoldingDomain& domain, const std::vector<double>& direction, double t,
                           double flip_limit, int max_slides, double kernel_fraction,
                           const std::function<double(double)>& search) {
  double travelled = t;
  int slides = 0;
  for (; slides < max_slides && t == flip_limit && travelled < 1.0; ++slides) {
    int first = -1;  // the triangle that stopped the piece
    flip_free_step(domain, direction, &first);
    if (first < 0 || domain.is_chart_triangle(first)) break;
    Face corners = domain.triangles[first];
    if (std::ranges::any_of(corners, [&](int v) { return std::ranges::count(domain.filler_only_vertices, v) > 0; }))
      break;
    std::sort(corners.begin(), corners.end());
    retriangulate_scaffold(domain);
    if (std::ranges::any_of(domain.vertex_triangles.row(corners[0]), [&](int f) {
          Face other = domain.triangles[f];
          std::sort(other.begin(), other.end());
          return other == corners;
        }))
      break;
    flip_limit = std::min(1.0 - travelled, kernel_fraction * flip_free_step(domain, direction));
    t = search(flip_limit);
    travelled += t;
  }
  return slides;
}

}  // namespace fa
