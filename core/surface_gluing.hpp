#pragma once
// Gluing a triangle soup into a surface (validation.hpp's repairs of non-manifold edges and
// vertices and of orientation): the edges shared by faces found in linear time, the faces glued
// pairwise across them, vertices split into their fans of glued faces, components oriented.
// The relation between faces, not shared vertex indices, is what these work on, so that a vertex
// where two fans meet or an edge of three faces can be taken apart.

#include <algorithm>
#include <array>
#include <functional>
#include <vector>

#include "core/mesh.hpp"
#include "core/repair_report.hpp"

namespace fa::gluing {

constexpr int kNone = -1;

// One undirected edge occurrence in a face: edge k of face f runs from corner k to corner k+1.
struct EdgeUse {
  int lo, hi, face, corner;
};

// Sorts `items` by bucket(item) in [0, num_buckets), then each bucket by `less`, stably: the order
// of a stable sort by (bucket, less) in linear time when the buckets are small, as a vertex's
// edges or faces are (insertion sort; std::stable_sort in a bucket of high valence). A comparison
// sort of the 5M edge uses of a 1.7M-face scan took most of its validation.
template <class Item, class Bucket, class Less>
std::vector<Item> bucket_sort(const std::vector<Item>& items, int num_buckets, Bucket bucket, Less less) {
  std::vector<int> bucket_start(num_buckets + 1, 0);
  for (const Item& item : items) ++bucket_start[bucket(item) + 1];
  for (int b = 0; b < num_buckets; ++b) bucket_start[b + 1] += bucket_start[b];
  std::vector<Item> sorted(items.size());
  std::vector<int> fill(bucket_start.begin(), bucket_start.end() - 1);
  for (const Item& item : items) sorted[fill[bucket(item)]++] = item;
  // By index, not pointer: an empty bucket's begin + 1 would point past the array (or, with no
  // items at all, offset a null data(); UBSan reported that for a file whose every face record
  // was unreadable).
  for (int b = 0; b < num_buckets; ++b) {
    const int begin = bucket_start[b], end = bucket_start[b + 1];
    if (end - begin > 32) {
      std::stable_sort(sorted.begin() + begin, sorted.begin() + end, less);
      continue;
    }
    for (int i = begin + 1; i < end; ++i)
      for (int j = i; j > begin && less(sorted[j], sorted[j - 1]); --j) std::swap(sorted[j - 1], sorted[j]);
  }
  return sorted;
}

// Groups the edge uses of `faces` by undirected edge; calls visit(begin, end) on each group,
// sorted by face then corner.
template <class Visit>
void for_each_edge_group(const std::vector<Face>& faces, Visit visit) {
  int num_vertices = 0;
  for (const Face& f : faces)
    for (int v : f) num_vertices = std::max(num_vertices, v + 1);
  std::vector<EdgeUse> uses;
  uses.reserve(3 * faces.size());
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = faces[f][k], b = faces[f][(k + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), f, k});
    }
  uses = bucket_sort(uses, num_vertices, [](const EdgeUse& u) { return u.lo; },
                     [](const EdgeUse& x, const EdgeUse& y) { return x.hi < y.hi; });
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    visit(uses.data() + i, uses.data() + j);
    i = j;
  }
}

// The surface as glued triangles: glue[f][k] is the face joined to f across its edge k (or kNone).
// Splitting vertices into fans and orienting both work on this relation, not on shared indices.
struct Gluing {
  std::vector<std::array<int, 3>> glue;

  void join(int f, int kf, int g, int kg) {
    glue[f][kf] = g;
    glue[g][kg] = f;
  }
  void cut(const std::vector<Face>& faces, int f, int k) {
    const int g = glue[f][k];
    if (g == kNone) return;
    for (int j = 0; j < 3; ++j)
      if (glue[g][j] == f && same_edge(faces[f], k, faces[g], j)) glue[g][j] = kNone;
    glue[f][k] = kNone;
  }
  static bool same_edge(const Face& a, int ka, const Face& b, int kb) {
    const int a0 = a[ka], a1 = a[(ka + 1) % 3], b0 = b[kb], b1 = b[(kb + 1) % 3];
    return (a0 == b0 && a1 == b1) || (a0 == b1 && a1 == b0);
  }
};

//! True when edge k of face f and edge j of face g run in the same direction (then the two faces
//! disagree in orientation).
bool same_direction(const Face& f, int k, const Face& g, int j);

//! Glues every edge shared by exactly two faces; on an edge with more faces only the first face
//! and its first oppositely oriented partner (or the second face) are glued. Returns the number
//! of edges with more than two faces.
int glue_shared_edges(const std::vector<Face>& faces, Gluing& gluing);

//! Vertex of every corner after splitting each vertex into its fans (the corners joined through
//! glued edges). The fan holding the lowest corner keeps the original index; the others get new
//! indices from `num_vertices` up, in order of their lowest corner. corner c = 3 * face + k.
//! `fans_added`: the new indices; `split_vertices`: the vertices with more than one fan.
std::vector<int> split_into_fans(const std::vector<Face>& faces, const Gluing& gluing, int num_vertices,
                                 int& fans_added, int& split_vertices);

//! The faces with the corners' vertices.
std::vector<Face> faces_from_corners(const std::vector<int>& corner_vertex);

//! Orients every glued component consistently by breadth-first search; a glued edge that
//! contradicts the orientation found so far (only possible on a non-orientable surface) is cut.
//! Flips the faces so that each component keeps the winding of most of its faces; counts the
//! flips and cuts in `report`. `before_first_cut`, if given, sees the faces and gluing just before
//! the first cut: some components flipped already, which keeps every fan, and no edge cut.
void orient_components(
    std::vector<Face>& faces, Gluing& gluing, RepairReport& report,
    const std::function<void(const std::vector<Face>&, const Gluing&)>& before_first_cut = {});

//! Cuts loose (unglues all edges of) every face on an edge that, with the current fans
//! (`split_faces`), is still shared by faces that are not a glued pair. Returns the number of
//! faces cut loose.
int cut_loose_unpaired_faces(const std::vector<Face>& split_faces, const std::vector<Face>& faces, Gluing& gluing);

}  // namespace fa::gluing
