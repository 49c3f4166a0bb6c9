#include "core/decimated_proxy.hpp"

#include <algorithm>
#include <limits>
#include <bit>
#include <cstdint>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

// A plane quadric (Garland & Heckbert 1997): the symmetric 4x4 matrix of sum_i area_i (n_i.x + d_i)^2,
// its upper triangle row by row.
struct Quadric {
  std::array<double, 10> q{};
  void add_plane(const Vec3& n, double d, double weight) {
    const double plane[4] = {n.x(), n.y(), n.z(), d};
    int k = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i; j < 4; ++j) q[k++] += weight * plane[i] * plane[j];
  }
  void add(const Quadric& other) {
    for (int k = 0; k < 10; ++k) q[k] += other.q[k];
  }
  double at(const Vec3& p) const {
    const double x = p.x(), y = p.y(), z = p.z();
    return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y + 2 * q[5] * y * z +
           2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
  }
};

// Half-edge collapses in priority order on flat arrays: each vertex keeps its cheapest collapse
// (into a neighbour, whose position stays) in a heap; a popped collapse that is stale is dropped,
// one that is no longer legal makes its vertex look for the next legal one.
class Collapser {
 public:
  Collapser(const Mesh& mesh, std::vector<char> fixed) : mesh_(mesh), faces_(mesh.faces), alive_(mesh.faces.size(), 1),
                                          vertex_faces_(mesh.positions.size()), quadrics_(mesh.positions.size()),
                                          stamp_(mesh.positions.size(), 0), into_(mesh.positions.size(), -1),
                                          queued_to_(mesh.positions.size(), -1),
                                          queued_cost_(mesh.positions.size(), 0.0), fixed_(std::move(fixed)) {
    for (int f = 0; f < static_cast<int>(faces_.size()); ++f) {
      const Face& face = faces_[f];
      const Vec3 cross = (mesh.positions[face[1]] - mesh.positions[face[0]]).cross(mesh.positions[face[2]] - mesh.positions[face[0]]);
      const double norm = cross.norm();
      for (int v : face) vertex_faces_[v].push_back(f);
      if (!(norm > 0.0)) continue;
      const Vec3 n = cross / norm;
      for (int v : face) quadrics_[v].add_plane(n, -n.dot(mesh.positions[face[0]]), 0.5 * norm);
    }
    for (int v = 0; v < mesh.num_vertices(); ++v) push_best(v);
  }

  //! Collapses until at most `target_faces` faces remain or no legal collapse is left.
  void run(int target_faces) {
    int faces = static_cast<int>(faces_.size());
    while (faces > target_faces && !heap_.empty()) {
      const Candidate top = heap_.pop();
      if (top.stamp != stamp_[top.from] || into_[top.from] >= 0) continue;
      queued_to_[top.from] = -1;
      if (!legal(top.from, top.to)) {
        blocked_.push_back(top.to);
        push_best(top.from);
        blocked_.clear();
        continue;
      }
      faces -= collapse(top.from, top.to);
    }
  }

  const std::vector<int>& into() const { return into_; }
  bool alive(int f) const { return alive_[f] != 0; }
  const Face& face(int f) const { return faces_[f]; }

 private:
  struct Candidate {
    int from, to, stamp;
  };

  // A bucket queue over the cost's float bits (sign off, 8 exponent and 4 mantissa bits: buckets
  // 2^(1/16) apart, monotone in the cost): O(1) per push and pop where a binary heap of millions of
  // stale entries spent most of the decimation in cache misses. Within a bucket the latest comes
  // first; the order is the same on every run.
  class BucketQueue {
   public:
    void push(double cost, const Candidate& candidate) {
      const int b = bucket(cost);
      buckets_[b].push_back(candidate);
      lowest_ = std::min(lowest_, b);
      ++size_;
    }
    bool empty() const { return size_ == 0; }
    Candidate pop() {
      while (buckets_[lowest_].empty()) ++lowest_;
      const Candidate top = buckets_[lowest_].back();
      buckets_[lowest_].pop_back();
      --size_;
      return top;
    }

   private:
    static int bucket(double cost) {
      const float value = static_cast<float>(std::min(cost, 1e38));
      return static_cast<int>(std::bit_cast<std::uint32_t>(value) >> 19);  // cost >= 0: sign bit 0
    }
    std::vector<std::vector<Candidate>> buckets_ = std::vector<std::vector<Candidate>>(1 << 12);
    int lowest_ = 1 << 12;
    size_t size_ = 0;
  };

  void compact(int v) {
    std::vector<int>& list = vertex_faces_[v];
    list.erase(std::remove_if(list.begin(), list.end(), [&](int f) { return !alive_[f]; }), list.end());
  }

  // The neighbours of v (sorted, unique) from its live faces.
  void neighbours(int v, std::vector<int>& out) {
    compact(v);
    out.clear();
    for (int f : vertex_faces_[v])
      for (int w : faces_[f])
        if (w != v) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  // Queues v's cheapest collapse unless the one queued already is the same.
  void push_best(int v) {
    if (fixed_[v]) return;
    neighbours(v, ring_);
    push_best_among(v, ring_);
  }

  // The same with v's neighbours (sorted) known. With collapses blocked, legal() computes v's ring
  // into ring_ again while `ring` may be ring_ itself: the same list, rewritten in place.
  void push_best_among(int v, const std::vector<int>& ring) {
    int best = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    for (int w : ring) {
      if (std::find(blocked_.begin(), blocked_.end(), w) != blocked_.end()) continue;
      if (!blocked_.empty() && !legal(v, w)) continue;
      const double cost = collapse_cost(v, w);
      if (cost < best_cost) best_cost = cost, best = w;  // ring ascending: ties keep the lower id
    }
    if (best == queued_to_[v] && (best < 0 || best_cost == queued_cost_[v])) return;
    queue(v, best, best_cost);
  }

  double collapse_cost(int from, int to) const {
    Quadric sum = quadrics_[from];
    sum.add(quadrics_[to]);
    return std::max(0.0, sum.at(mesh_.positions[to]));
  }

  void queue(int from, int to, double cost) {
    ++stamp_[from];
    queued_to_[from] = to;
    queued_cost_[from] = cost;
    if (to >= 0) heap_.push(cost, {from, to, stamp_[from]});
  }

  // The link condition (the two ends share exactly the two vertices opposite the edge) and no
  // face of `from` turning over (by more than 90 degrees) or degenerating when it moves onto `to`.
  bool legal(int from, int to) {
    neighbours(from, ring_);
    neighbours(to, other_ring_);
    int common = 0;
    for (size_t i = 0, j = 0; i < ring_.size() && j < other_ring_.size();) {
      if (ring_[i] < other_ring_[j]) ++i;
      else if (ring_[i] > other_ring_[j]) ++j;
      else ++common, ++i, ++j;
    }
    if (common != 2) return false;
    const Vec3& target = mesh_.positions[to];
    for (int f : vertex_faces_[from]) {
      const Face& face = faces_[f];
      if (face[0] == to || face[1] == to || face[2] == to) continue;
      const int k = corner_of(face, from);
      const Vec3& a = mesh_.positions[face[(k + 1) % 3]];
      const Vec3& b = mesh_.positions[face[(k + 2) % 3]];
      const Vec3 before = (a - mesh_.positions[from]).cross(b - mesh_.positions[from]);
      const Vec3 after = (a - target).cross(b - target);
      if (!(after.dot(before) > 0.0)) return false;
    }
    return true;
  }

  // Moves `from` onto `to`; returns how many faces went.
  int collapse(int from, int to) {
    int removed = 0;
    for (int f : vertex_faces_[from]) {
      Face& face = faces_[f];
      if (face[0] == to || face[1] == to || face[2] == to) {
        alive_[f] = 0;
        ++removed;
      } else {
        face[corner_of(face, from)] = to;
        vertex_faces_[to].push_back(f);
      }
    }
    vertex_faces_[from].clear();
    vertex_faces_[from].shrink_to_fit();
    into_[from] = to;
    quadrics_[to].add(quadrics_[from]);
    // Only the collapses into `to` changed cost (its quadric grew) or appeared (the neighbours
    // `from` brings): a neighbour queued into `to` or `from` looks again, every other one only
    // weighs its new option against the queued one. Legality is checked again when popped.
    neighbours(to, update_);
    if (!fixed_[to]) push_best_among(to, update_);
    for (int w : update_) {
      if (fixed_[w]) continue;
      if (queued_to_[w] == to || queued_to_[w] == from || queued_to_[w] < 0) {
        push_best(w);
        continue;
      }
      const double cost = collapse_cost(w, to);
      if (cost < queued_cost_[w] || (cost == queued_cost_[w] && to < queued_to_[w])) queue(w, to, cost);
    }
    return removed;
  }

  const Mesh& mesh_;
  std::vector<Face> faces_;
  std::vector<char> alive_;
  std::vector<std::vector<int>> vertex_faces_;
  std::vector<Quadric> quadrics_;
  std::vector<int> stamp_, into_;
  std::vector<int> queued_to_;       //!< the collapse queued for each vertex (-1: none)
  std::vector<double> queued_cost_;
  std::vector<char> fixed_;
  BucketQueue heap_;
  std::vector<int> ring_, other_ring_, update_, blocked_;
};

// The point of triangle (a, b, c) nearest to p, as barycentric weights: p's projection onto the
// triangle's plane where it falls inside the triangle, otherwise the nearest of the three edges'
// nearest points (also for a degenerate triangle, which has no plane).
std::array<double, 3> nearest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a, w = p - a;
  const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v), wu = w.dot(u), wv = w.dot(v);
  const double gram = uu * vv - uv * uv;  // |u × v|²
  if (gram > 1e-12 * uu * vv) {
    const double s = (vv * wu - uv * wv) / gram, t = (uu * wv - uv * wu) / gram;
    if (s >= 0.0 && t >= 0.0 && s + t <= 1.0) return {1.0 - s - t, s, t};
  }
  const Vec3* corners[3] = {&a, &b, &c};
  std::array<double, 3> nearest = {1.0, 0.0, 0.0};
  double least = w.squaredNorm();
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const Vec3 edge = *corners[j] - *corners[i];
    const double length = edge.squaredNorm();
    const double t = length > 0.0 ? std::clamp((p - *corners[i]).dot(edge) / length, 0.0, 1.0) : 0.0;
    const double squared = (*corners[i] + t * edge - p).squaredNorm();
    if (squared < least) {
      least = squared;
      nearest = {0.0, 0.0, 0.0};
      nearest[i] = 1.0 - t;
      nearest[j] = t;
    }
  }
  return nearest;
}

// Every vertex its own carrier (a mesh already at or below the target).
DecimatedProxy identity_proxy(const Mesh& mesh) {
  DecimatedProxy proxy{mesh, std::vector<ProxyCarrier>(mesh.positions.size()), std::vector<int>(mesh.positions.size())};
  for (int v = 0; v < mesh.num_vertices(); ++v) proxy.fine_vertex[v] = v;
  std::vector<char> used(mesh.positions.size(), 0);
  for (const Face& face : mesh.faces)
    for (int v : face) used[v] = 1;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (used[v]) proxy.carriers[v] = {{v, v, v}, {1.0f, 0.0f, 0.0f}};
  return proxy;
}

//! decimate_proxy on a mesh already in breadth-first order, with its boundary vertices `fixed`.
DecimatedProxy decimate_in_order(const Mesh& mesh, std::vector<char> fixed, int target_faces);

}  // namespace

int ProxyCarrier::nearest() const {
  int best = 0;
  for (int j = 1; j < 3; ++j)
    if (weight[j] > weight[best]) best = j;
  return corner[best];
}

DecimatedProxy decimate_proxy(const Mesh& mesh, int target_faces) {
  return decimate_proxy(mesh, build_topology(mesh), target_faces);
}

DecimatedProxy decimate_proxy(const Mesh& mesh, const Topology& topology, int target_faces) {
  if (target_faces < 4) throw InputError("proxy decimation: target_faces must be >= 4, got " + std::to_string(target_faces));
  if (mesh.num_faces() <= target_faces) return identity_proxy(mesh);
  // Rings and the link condition mean nothing at a non-manifold edge or vertex: check first.
  const ManifoldDefects defects = find_manifold_defects(mesh, topology);
  if (!defects.oriented_manifold())
    throw InputError("proxy decimation needs an oriented manifold; vertex " +
                     std::to_string(defects.first_bad_vertex) + " is at a defect");

  // The collapses walk rings: in breadth-first order (from the first vertex of each component) a
  // ring is near in memory, where a Loop-subdivided mesh lists its edge vertices after all the
  // others. Boundary vertices stay, so the proxy keeps the outline of an open surface.
  const int nv = mesh.num_vertices();
  std::vector<int> order, rank;
  breadth_first_vertex_order(topology, nv, order, rank);
  Mesh local;
  local.positions.reserve(nv);
  for (int v : order) local.positions.push_back(mesh.positions[v]);
  local.faces.reserve(mesh.faces.size());
  for (const Face& face : mesh.faces) local.faces.push_back({rank[face[0]], rank[face[1]], rank[face[2]]});
  std::vector<char> fixed(nv, 0);
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.is_boundary_edge(e)) fixed[rank[topology.edges[e][0]]] = fixed[rank[topology.edges[e][1]]] = 1;

  DecimatedProxy proxy = decimate_in_order(local, std::move(fixed), target_faces);
  for (int& v : proxy.fine_vertex) v = order[v];
  std::vector<ProxyCarrier> carriers(nv);
  for (int v = 0; v < nv; ++v) carriers[v] = proxy.carriers[rank[v]];
  proxy.carriers = std::move(carriers);
  return proxy;
}

namespace {

DecimatedProxy decimate_in_order(const Mesh& mesh, std::vector<char> fixed, int target_faces) {
  const int nv = mesh.num_vertices();
  Collapser collapser(mesh, std::move(fixed));
  collapser.run(target_faces);
  const std::vector<int>& into = collapser.into();

  // The proxy keeps the surviving vertices in order; a removed vertex follows its collapses
  // (each into a vertex removed later or surviving) to the one it ended in.
  DecimatedProxy proxy;
  std::vector<int> proxy_index(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (into[v] < 0) {
      proxy_index[v] = proxy.mesh.num_vertices();
      proxy.mesh.positions.push_back(mesh.positions[v]);
      proxy.fine_vertex.push_back(v);
    }
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (collapser.alive(f)) {
      const Face& face = collapser.face(f);
      proxy.mesh.faces.push_back({proxy_index[face[0]], proxy_index[face[1]], proxy_index[face[2]]});
    }
  std::vector<int> end(nv, -1);
  for (int v = 0; v < nv; ++v) {
    int u = v;
    while (into[u] >= 0 && end[u] < 0) u = into[u];
    const int last = into[u] < 0 ? u : end[u];
    for (int w = v; w != u; w = into[w]) end[w] = last;  // path compression
    end[u] = last;
  }

  const Topology proxy_topology = build_topology(proxy.mesh);
  std::vector<char> used(nv, 0);
  for (const Face& face : mesh.faces)
    for (int v : face) used[v] = 1;
  proxy.carriers.resize(nv);
  tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& range) {
    for (int v = range.begin(); v < range.end(); ++v) {
      if (!used[v]) continue;
      const int p = proxy_index[end[v]];
      ProxyCarrier& carrier = proxy.carriers[v];
      if (end[v] == v || proxy_topology.vertex_faces.row_size(p) == 0) {
        carrier = {{p, p, p}, {1.0f, 0.0f, 0.0f}};
        continue;
      }
      double best = std::numeric_limits<double>::infinity();
      for (int f : proxy_topology.vertex_faces.row(p)) {
        const Face& face = proxy.mesh.faces[f];
        const std::array<double, 3> w = nearest_on_triangle(mesh.positions[v], proxy.mesh.positions[face[0]],
                                                            proxy.mesh.positions[face[1]], proxy.mesh.positions[face[2]]);
        const Vec3 point = w[0] * proxy.mesh.positions[face[0]] + w[1] * proxy.mesh.positions[face[1]] +
                           w[2] * proxy.mesh.positions[face[2]];
        const double squared = (point - mesh.positions[v]).squaredNorm();
        if (squared < best) {
          best = squared;
          carrier = {face, {static_cast<float>(w[0]), static_cast<float>(w[1]), static_cast<float>(w[2])}};
        }
      }
    }
  });
  return proxy;
}

}  // namespace
}  // namespace fa
