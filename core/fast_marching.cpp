#include "core/fast_marching.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include <tbb/parallel_for.h>

namespace fa {
namespace {

// An obtuse corner whose unfolding has not reached the section after this many triangles keeps
// its obtuse triangle; on real meshes the section is reached within a few steps.
constexpr int kMaxUnfoldSteps = 24;
// Relative slack on the segment test of the planar update (the ray through an end point of the
// opposite edge must count as crossing it, whatever the rounding).
constexpr double kSegmentSlack = 1e-12;

using Propagation = FastMarchingSolver::Propagation;

// The marching front: per-vertex state in one array (one cache line per visit) and a binary
// min-heap of the tentative vertices with decrease-key.
class Front {
 public:
  static constexpr int kFar = -1, kAccepted = -2;
  struct Vertex {
    double distance = kUnreachable;
    int origin = -1;  // index of the source the value comes from
    int slot = kFar;  // place in the heap, or kFar / kAccepted
  };

  explicit Front(int num_vertices) : vertices_(num_vertices) {}

  Vertex& operator[](int v) { return vertices_[v]; }
  bool accepted(int v) const { return vertices_[v].slot == kAccepted; }
  bool empty() const { return heap_.empty(); }
  //! The nearest tentative vertex (the front must not be empty).
  int nearest() const { return heap_.front().second; }

  //! Lowers the tentative distance of a vertex that is not accepted.
  void offer(int v, double distance, int origin) {
    Vertex& vertex = vertices_[v];
    vertex.distance = distance;
    vertex.origin = origin;
    if (vertex.slot == kFar) {
      vertex.slot = static_cast<int>(heap_.size());
      heap_.push_back({distance, v});
    } else {
      heap_[vertex.slot].first = distance;
    }
    sift_up(vertex.slot);
  }

  //! Removes the nearest tentative vertex and marks it accepted.
  int accept_nearest() {
    const int top = heap_.front().second;
    vertices_[top].slot = kAccepted;
    const auto last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      vertices_[last.second].slot = 0;
      sift_down(0);
    }
    return top;
  }

 private:
  void place(int i, std::pair<double, int> item) {
    heap_[i] = item;
    vertices_[item.second].slot = i;
  }
  void sift_up(int i) {
    const auto item = heap_[i];
    while (i > 0) {
      const int parent = (i - 1) / 2;
      if (!(item.first < heap_[parent].first)) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, item);
  }
  void sift_down(int i) {
    const auto item = heap_[i];
    const int n = static_cast<int>(heap_.size());
    while (true) {
      int child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && heap_[child + 1].first < heap_[child].first) ++child;
      if (!(heap_[child].first < item.first)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, item);
  }

  std::vector<Vertex> vertices_;
  std::vector<std::pair<double, int>> heap_;  // (distance, vertex)
};

// The propagation from `known` (at known_pos, the target at the origin) through `other`.
Propagation make_propagation(int target, int other, const Vec2& known_pos, const Vec2& other_pos) {
  Propagation p;
  p.target = target;
  p.other = other;
  p.length_known = known_pos.norm();
  // Rotate the pair so that known lies on the positive x axis and other above it.
  const double length_other = other_pos.norm();
  const double cos_angle = known_pos.dot(other_pos);
  const double sin_angle = std::abs(known_pos.x() * other_pos.y() - known_pos.y() * other_pos.x());
  const double scale = p.length_known * length_other;
  if (scale <= 0.0 || sin_angle <= 1e-12 * scale) return p;  // degenerate: edges only
  const double other_x = length_other * cos_angle / scale;
  const double other_y = length_other * sin_angle / scale;
  const double ab_x = other_x - p.length_known, ab_y = other_y;
  p.edge_length = std::sqrt(ab_x * ab_x + ab_y * ab_y);
  // The edge direction is ab / d and the normal away from the origin is (ab_y, -ab_x) / d.
  p.target_along = -p.length_known * ab_x / p.edge_length;
  p.target_across = -p.length_known * ab_y / p.edge_length;
  return p;
}

// The value at the origin (the target) of a planar wave from the point source at distance ta from
// the known vertex a and tb from the other vertex b, on the far side of edge ab; infinity if there
// is no such source or its ray to the origin misses the edge (then the edges give the value).
double planar_update(double ta, double tb, const Propagation& u) {
  const double d = u.edge_length;
  if (d <= 0.0) return kUnreachable;
  // Source S in the frame of edge ab: (x along ab from a, h away from the origin).
  const double x = ((ta - tb) * (ta + tb) + d * d) / (2.0 * d);
  const double h_squared = (ta - x) * (ta + x);
  // A source on the edge itself (ta + tb = d) must not be lost to rounding.
  if (h_squared < -kSegmentSlack * (ta * ta + d * d)) return kUnreachable;
  const double h = std::sqrt(std::max(0.0, h_squared));
  const double origin_x = u.target_along, origin_h = u.target_across;
  const double t = h / (h - origin_h);
  const double crossing = x + t * (origin_x - x);
  if (crossing < -kSegmentSlack * d || crossing > (1.0 + kSegmentSlack) * d) return kUnreachable;
  const double dx = x - origin_x, dh = h - origin_h;
  return std::sqrt(dx * dx + dh * dh);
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

}  // namespace

FastMarchingSolver::FastMarchingSolver(const Mesh& mesh) : FastMarchingSolver(mesh, build_topology(mesh)) {}

FastMarchingSolver::FastMarchingSolver(const Mesh& mesh, const Topology& topology) {
  const int num_vertices = mesh.num_vertices(), num_faces = mesh.num_faces();
  isolated_.assign(num_vertices, 0);
  for (int v = 0; v < num_vertices; ++v) isolated_[v] = topology.vertex_faces.row_size(v) == 0;

  // Every corner (face f, corner k at vertex c, other corners a and b) laid out with c at the
  // origin, and the split vertex of the obtuse ones (found in parallel: the unfolding is the
  // expensive part).
  struct Corner {
    Vec2 a_pos, b_pos, split_pos;
    int split = -1;
    bool unsplit_obtuse = false;
  };
  std::vector<Corner> corners(3 * static_cast<size_t>(num_faces));
  tbb::parallel_for(0, num_faces, [&](int f) {
    const Face& face = mesh.faces[f];
    if (is_degenerate_index(face)) return;
    for (int k = 0; k < 3; ++k) {
      const int c = face[k], a = face[(k + 1) % 3], b = face[(k + 2) % 3];
      const Vec3 ea = mesh.positions[a] - mesh.positions[c];
      const Vec3 eb = mesh.positions[b] - mesh.positions[c];
      const double la = ea.norm(), lb = eb.norm();
      const double cos_angle = la > 0.0 && lb > 0.0 ? ea.dot(eb) / (la * lb) : 1.0;
      const double sin_angle = la > 0.0 && lb > 0.0 ? ea.cross(eb).norm() / (la * lb) : 0.0;
      Corner& corner = corners[3 * static_cast<size_t>(f) + k];
      corner.a_pos = Vec2(la, 0.0);
      corner.b_pos = Vec2(lb * cos_angle, lb * sin_angle);
      if (cos_angle < 0.0 && sin_angle > 0.0) {
        std::tie(corner.split, corner.split_pos) =
            find_split_vertex(mesh, topology, c, f, a, b, corner.a_pos, corner.b_pos);
        corner.unsplit_obtuse = corner.split < 0;
      }
    }
  });

  // Each update triangle (c; p, q) goes into the lists of p and of q.
  const auto for_each_triangle = [&](auto&& visit) {
    for (int f = 0; f < num_faces; ++f) {
      const Face& face = mesh.faces[f];
      if (is_degenerate_index(face)) continue;
      for (int k = 0; k < 3; ++k) {
        const Corner& corner = corners[3 * static_cast<size_t>(f) + k];
        const int c = face[k], a = face[(k + 1) % 3], b = face[(k + 2) % 3];
        if (corner.split < 0) {
          visit(c, a, b, corner.a_pos, corner.b_pos);
        } else {
          visit(c, a, corner.split, corner.a_pos, corner.split_pos);
          visit(c, corner.split, b, corner.split_pos, corner.b_pos);
        }
      }
    }
  };
  // The march works on vertices renumbered in breadth-first order, so that the lists and states
  // it touches one after the other lie close in memory (input meshes often come in no useful order).
  breadth_first_vertex_order(topology, num_vertices, vertex_order_, internal_index_);
  const std::vector<int>& rank = internal_index_;
  propagation_offsets_.assign(num_vertices + 1, 0);
  for_each_triangle([&](int, int p, int q, const Vec2&, const Vec2&) {
    ++propagation_offsets_[rank[p] + 1];
    ++propagation_offsets_[rank[q] + 1];
  });
  for (int v = 0; v < num_vertices; ++v) propagation_offsets_[v + 1] += propagation_offsets_[v];
  propagations_.resize(propagation_offsets_.back());
  std::vector<int> fill(propagation_offsets_.begin(), propagation_offsets_.end() - 1);
  for_each_triangle([&](int c, int p, int q, const Vec2& p_pos, const Vec2& q_pos) {
    propagations_[fill[rank[p]]++] = make_propagation(rank[c], rank[q], p_pos, q_pos);
    propagations_[fill[rank[q]]++] = make_propagation(rank[c], rank[p], q_pos, p_pos);
  });
  for (const Corner& corner : corners) unsplit_obtuse_corners_ += corner.unsplit_obtuse;
}

void FastMarchingSolver::march(std::span<const int> sources, std::vector<double>& distance,
                               const std::vector<double>* bound) const {
  const int n = num_vertices();
  Front front(n);
  // Each value remembers its source: a planar update through two vertices reached from
  // different sources would place a virtual source that is neither, and undershoot.
  for (size_t i = 0; i < sources.size(); ++i)
    front.offer(internal_index_[sources[i]], 0.0, static_cast<int>(i));
  while (!front.empty()) {
    const int v = front.accept_nearest();
    // The march waits on memory, not on arithmetic: the propagations of the vertex most likely
    // accepted next (the nearest one now) are fetched while this one's are worked through.
    if (!front.empty()) {
      const int next = front.nearest();
      const char* begin = reinterpret_cast<const char*>(propagations_.data() + propagation_offsets_[next]);
      const char* end = reinterpret_cast<const char*>(propagations_.data() + propagation_offsets_[next + 1]);
      for (const char* line = begin; line < end; line += 64) __builtin_prefetch(line);
    }
    const double tv = front[v].distance;
    if (bound && tv >= (*bound)[vertex_order_[v]]) continue;  // another source is nearer: the front stops here
    const int from = front[v].origin;
    for (int i = propagation_offsets_[v]; i < propagation_offsets_[v + 1]; ++i) {
      const Propagation& p = propagations_[i];
      const Front::Vertex& target = front[p.target];
      if (target.slot == Front::kAccepted) continue;
      double value = tv + p.length_known;
      const Front::Vertex& other = front[p.other];
      if (other.slot == Front::kAccepted && other.origin == from)
        value = std::min(value, planar_update(tv, other.distance, p));
      if (value < target.distance) front.offer(p.target, value, from);
    }
  }
  distance.resize(n);
  for (int v = 0; v < n; ++v) distance[vertex_order_[v]] = front[v].distance;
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
