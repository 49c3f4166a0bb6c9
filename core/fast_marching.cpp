#include "core/fast_marching.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fa {
namespace {

// An obtuse corner whose unfolding has not reached the section after this many triangles keeps
// its obtuse triangle; on real meshes the section is reached within a few steps.
constexpr int kMaxUnfoldSteps = 24;
// Relative slack on the segment test of the planar update (the ray through an end point of the
// opposite edge must count as crossing it, whatever the rounding).
constexpr double kSegmentSlack = 1e-12;

using Update = FastMarchingSolver::UpdateTriangle;

// Min-heap of vertices keyed by tentative distance, with decrease-key.
class VertexHeap {
 public:
  explicit VertexHeap(int num_vertices) : slot_(num_vertices, -1) {}

  bool empty() const { return items_.empty(); }

  void push_or_decrease(int vertex, double key) {
    int i = slot_[vertex];
    if (i < 0) {
      i = static_cast<int>(items_.size());
      items_.push_back({key, vertex});
    } else {
      items_[i].first = key;
    }
    sift_up(i);
  }

  int pop() {
    const int top = items_.front().second;
    slot_[top] = -1;
    const auto last = items_.back();
    items_.pop_back();
    if (!items_.empty()) {
      items_[0] = last;
      slot_[last.second] = 0;
      sift_down(0);
    }
    return top;
  }

 private:
  void place(int i, std::pair<double, int> item) {
    items_[i] = item;
    slot_[item.second] = i;
  }
  void sift_up(int i) {
    const auto item = items_[i];
    while (i > 0) {
      const int parent = (i - 1) / 2;
      if (!(item.first < items_[parent].first)) break;
      place(i, items_[parent]);
      i = parent;
    }
    place(i, item);
  }
  void sift_down(int i) {
    const auto item = items_[i];
    const int n = static_cast<int>(items_.size());
    while (true) {
      int child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && items_[child + 1].first < items_[child].first) ++child;
      if (!(items_[child].first < item.first)) break;
      place(i, items_[child]);
      i = child;
    }
    place(i, item);
  }

  std::vector<std::pair<double, int>> items_;  // (key, vertex)
  std::vector<int> slot_;                      // #V: index in items_, or -1
};

Update make_update(int a, int b, const Vec2& a_pos, const Vec2& b_pos) {
  Update update;
  update.a = a;
  update.b = b;
  update.length_a = a_pos.norm();
  update.length_b = b_pos.norm();
  // Rotate the pair so that a lies on the positive x axis and b above it.
  const double cos_angle = a_pos.dot(b_pos);
  const double sin_angle = std::abs(a_pos.x() * b_pos.y() - a_pos.y() * b_pos.x());
  const double scale = update.length_a * update.length_b;
  if (scale <= 0.0 || sin_angle <= 1e-12 * scale) return update;  // degenerate: edges only
  const Vec2 b_local(update.length_b * cos_angle / scale, update.length_b * sin_angle / scale);
  const Vec2 ab = b_local - Vec2(update.length_a, 0.0);
  update.length_ab = ab.norm();
  update.ab_x = ab.x() / update.length_ab;
  update.ab_y = ab.y() / update.length_ab;
  return update;
}

// The value at the origin of a planar wave from the point source at distance ta from a and tb
// from b, on the far side of edge ab; infinity if there is no such source or its ray to the
// origin misses the edge (then the edges give the value).
double planar_update(double ta, double tb, const Update& u) {
  const double d = u.length_ab;
  if (d <= 0.0) return kUnreachable;
  // Source S in the frame of edge ab: (x along ab from a, h away from the origin).
  const double x = ((ta - tb) * (ta + tb) + d * d) / (2.0 * d);
  const double h_squared = (ta - x) * (ta + x);
  // A source on the edge itself (ta + tb = d) must not be lost to rounding.
  if (h_squared < -kSegmentSlack * (ta * ta + d * d)) return kUnreachable;
  const double h = std::sqrt(std::max(0.0, h_squared));
  // The origin in the same frame: a is at (length_a, 0), the edge normal away from it is
  // (ab_y, -ab_x).
  const double origin_x = -u.length_a * u.ab_x;
  const double origin_h = -u.length_a * u.ab_y;  // < 0
  const double t = h / (h - origin_h);
  const double crossing = x + t * (origin_x - x);
  if (crossing < -kSegmentSlack * d || crossing > (1.0 + kSegmentSlack) * d) return kUnreachable;
  return std::hypot(x - origin_x, h - origin_h);
}

int edge_slot(const Face& face, int p, int q) {
  for (int k = 0; k < 3; ++k) {
    const int s = face[k], e = face[(k + 1) % 3];
    if ((s == p && e == q) || (s == q && e == p)) return k;
  }
  return -1;
}

bool is_degenerate_index(const Face& face) {
  return face[0] == face[1] || face[1] == face[2] || face[0] == face[2];
}

// Kimmel & Sethian's split of the obtuse corner at vertex c of face f (a, b its other corners,
// laid out at a_pos, b_pos with c at the origin): unfolds the faces beyond edge ab along the
// section of directions at acute angles to both ca and cb until a vertex falls inside it.
// Returns that vertex and its unfolded position, or -1.
std::pair<int, Vec2> find_split_vertex(const Mesh& mesh, const Topology& topology, int c, int f, int a,
                                       int b, const Vec2& a_pos, const Vec2& b_pos) {
  const Vec2 dir_a = a_pos.normalized(), dir_b = b_pos.normalized();
  int p = a, q = b, face = f;
  Vec2 p_pos = a_pos, q_pos = b_pos, behind(0.0, 0.0);
  for (int step = 0; step < kMaxUnfoldSteps; ++step) {
    const int slot = edge_slot(mesh.faces[face], p, q);
    const int next = slot < 0 ? -1 : topology.face_neighbors[face][slot];
    if (next < 0 || is_degenerate_index(mesh.faces[next])) break;
    int w = -1;
    for (int k = 0; k < 3; ++k)
      if (mesh.faces[next][k] != p && mesh.faces[next][k] != q) w = mesh.faces[next][k];
    if (w < 0 || w == c || w == a || w == b) break;
    const double pw = (mesh.positions[w] - mesh.positions[p]).norm();
    const double qw = (mesh.positions[w] - mesh.positions[q]).norm();
    const double e = (q_pos - p_pos).norm();
    if (e <= 0.0) break;
    const Vec2 u = (q_pos - p_pos) / e;
    Vec2 n(-u.y(), u.x());
    if (n.dot(behind - p_pos) > 0.0) n = -n;
    const double x = (pw * pw - qw * qw + e * e) / (2.0 * e);
    const double y = std::sqrt(std::max(0.0, pw * pw - x * x));
    const Vec2 w_pos = p_pos + x * u + y * n;
    const double along_a = w_pos.dot(dir_a), along_b = w_pos.dot(dir_b);
    if (along_a > 0.0 && along_b > 0.0) return {w, w_pos};
    if (along_a <= 0.0 && along_b <= 0.0) break;
    if (along_b <= 0.0) {  // w lies on a's side of the section: the section leaves through wq
      behind = p_pos;
      p = w;
      p_pos = w_pos;
    } else {
      behind = q_pos;
      q = w;
      q_pos = w_pos;
    }
    face = next;
  }
  return {-1, Vec2::Zero()};
}

Csr rows_from_pairs(int num_rows, std::vector<std::pair<int, int>>& pairs) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  Csr csr;
  csr.offsets.assign(num_rows + 1, 0);
  for (const auto& [row, item] : pairs) ++csr.offsets[row + 1];
  for (int r = 0; r < num_rows; ++r) csr.offsets[r + 1] += csr.offsets[r];
  csr.list.reserve(pairs.size());
  for (const auto& pair : pairs) csr.list.push_back(pair.second);
  return csr;
}

}  // namespace

FastMarchingSolver::FastMarchingSolver(const Mesh& mesh) : FastMarchingSolver(mesh, build_topology(mesh)) {}

FastMarchingSolver::FastMarchingSolver(const Mesh& mesh, const Topology& topology) {
  const int num_vertices = mesh.num_vertices();
  isolated_.assign(num_vertices, 0);
  update_offsets_.assign(num_vertices + 1, 0);
  std::vector<std::pair<int, int>> dependent_pairs;
  for (int c = 0; c < num_vertices; ++c) {
    isolated_[c] = topology.vertex_faces.row_size(c) == 0;
    for (const int f : topology.vertex_faces.row(c)) {
      const Face& face = mesh.faces[f];
      if (is_degenerate_index(face)) continue;
      const int corner = face[0] == c ? 0 : face[1] == c ? 1 : 2;
      const int a = face[(corner + 1) % 3], b = face[(corner + 2) % 3];
      const Vec3 ea = mesh.positions[a] - mesh.positions[c];
      const Vec3 eb = mesh.positions[b] - mesh.positions[c];
      const double la = ea.norm(), lb = eb.norm();
      const double cos_angle = la > 0.0 && lb > 0.0 ? ea.dot(eb) / (la * lb) : 1.0;
      const double sin_angle = la > 0.0 && lb > 0.0 ? ea.cross(eb).norm() / (la * lb) : 0.0;
      const Vec2 a_pos(la, 0.0), b_pos(lb * cos_angle, lb * sin_angle);
      std::pair<int, Vec2> split{-1, Vec2::Zero()};
      if (cos_angle < 0.0 && sin_angle > 0.0) {
        split = find_split_vertex(mesh, topology, c, f, a, b, a_pos, b_pos);
        if (split.first < 0) ++unsplit_obtuse_corners_;
      }
      if (split.first >= 0) {
        updates_.push_back(make_update(a, split.first, a_pos, split.second));
        updates_.push_back(make_update(split.first, b, split.second, b_pos));
      } else {
        updates_.push_back(make_update(a, b, a_pos, b_pos));
      }
    }
    update_offsets_[c + 1] = static_cast<int>(updates_.size());
    for (int i = update_offsets_[c]; i < update_offsets_[c + 1]; ++i) {
      dependent_pairs.emplace_back(updates_[i].a, c);
      dependent_pairs.emplace_back(updates_[i].b, c);
    }
  }
  dependents_ = rows_from_pairs(num_vertices, dependent_pairs);
}

void FastMarchingSolver::march(std::span<const int> sources, std::vector<double>& distance,
                               const std::vector<double>* bound) const {
  const int n = num_vertices();
  distance.assign(n, kUnreachable);
  std::vector<char> accepted(n, 0);
  // Which source each value comes from: a planar update through two vertices reached from
  // different sources would place a virtual source that is neither, and undershoot.
  std::vector<int> origin(n, -1);
  VertexHeap heap(n);
  for (size_t i = 0; i < sources.size(); ++i) {
    distance[sources[i]] = 0.0;
    origin[sources[i]] = static_cast<int>(i);
    heap.push_or_decrease(sources[i], 0.0);
  }
  while (!heap.empty()) {
    const int v = heap.pop();
    accepted[v] = 1;
    const double tv = distance[v];
    if (bound && tv >= (*bound)[v]) continue;  // another source is nearer: the front stops here
    const int from = origin[v];
    for (const int c : dependents_.row(v)) {
      if (accepted[c]) continue;
      double best = distance[c];
      int best_origin = origin[c];
      const auto offer = [&](double value) {
        if (value < best) {
          best = value;
          best_origin = from;
        }
      };
      for (int i = update_offsets_[c]; i < update_offsets_[c + 1]; ++i) {
        const Update& u = updates_[i];
        if (u.a == v) {
          offer(tv + u.length_a);
          if (accepted[u.b] && origin[u.b] == from) offer(planar_update(tv, distance[u.b], u));
        } else if (u.b == v) {
          offer(tv + u.length_b);
          if (accepted[u.a] && origin[u.a] == from) offer(planar_update(distance[u.a], tv, u));
        }
      }
      if (best < distance[c]) {
        distance[c] = best;
        origin[c] = best_origin;
        heap.push_or_decrease(c, best);
      }
    }
  }
}

std::vector<double> FastMarchingSolver::distances(std::span<const int> sources) const {
  check_geodesic_sources(sources, isolated_);
  std::vector<double> distance;
  march(sources, distance, nullptr);
  return distance;
}

void FastMarchingSolver::lower_distances(int source, std::vector<double>& nearest,
                                         std::vector<int>& nearest_source) const {
  const int sources[] = {source};
  check_geodesic_sources(sources, isolated_);
  std::vector<double> distance;
  march(sources, distance, &nearest);
  for (int v = 0; v < num_vertices(); ++v)
    if (distance[v] < nearest[v]) {
      nearest[v] = distance[v];
      nearest_source[v] = source;
    }
}

std::vector<double> fast_marching_distances(const Mesh& mesh, std::span<const int> sources) {
  return FastMarchingSolver(mesh).distances(sources);
}

}  // namespace fa
