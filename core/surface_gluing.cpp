#include "core/surface_gluing.hpp"

#include "core/union_find.hpp"

namespace fa::gluing {

bool same_direction(const Face& f, int k, const Face& g, int j) {
  return f[k] == g[j] && f[(k + 1) % 3] == g[(j + 1) % 3];
}

int glue_shared_edges(const std::vector<Face>& faces, Gluing& gluing) {
  gluing.glue.assign(faces.size(), {kNone, kNone, kNone});
  int non_manifold = 0;
  for_each_edge_group(faces, [&](const EdgeUse* begin, const EdgeUse* end) {
    const long count = end - begin;
    if (count < 2) return;
    if (count > 2) ++non_manifold;
    const EdgeUse& first = begin[0];
    const EdgeUse* partner = begin + 1;
    for (const EdgeUse* u = begin + 1; u != end; ++u)
      if (!same_direction(faces[first.face], first.corner, faces[u->face], u->corner)) {
        partner = u;
        break;
      }
    gluing.join(first.face, first.corner, partner->face, partner->corner);
  });
  return non_manifold;
}

std::vector<int> split_into_fans(const std::vector<Face>& faces, const Gluing& gluing, int num_vertices,
                                 int& fans_added, int& split_vertices) {
  const int corners = 3 * static_cast<int>(faces.size());
  UnionFind corner_sets(corners);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = gluing.glue[f][k];
      if (g == kNone || g < f) continue;
      for (int side = 0; side < 2; ++side) {
        const int corner_f = (k + side) % 3;
        const int v = faces[f][corner_f];
        for (int j = 0; j < 3; ++j)
          if (faces[g][j] == v) corner_sets.unite(3 * f + corner_f, 3 * g + j);
      }
    }
  std::vector<int> corner_vertex(corners, kNone);
  std::vector<int> root_vertex(corners, kNone);
  std::vector<char> vertex_taken(num_vertices, 0);
  std::vector<char> vertex_split(num_vertices, 0);
  int next_vertex = num_vertices;
  fans_added = 0;
  for (int c = 0; c < corners; ++c) {
    const int root = corner_sets.find(c);
    if (root_vertex[root] == kNone) {
      const int v = faces[c / 3][c % 3];
      if (!vertex_taken[v]) {
        vertex_taken[v] = 1;
        root_vertex[root] = v;
      } else {
        root_vertex[root] = next_vertex++;
        ++fans_added;
        vertex_split[v] = 1;
      }
    }
    corner_vertex[c] = root_vertex[root];
  }
  split_vertices = static_cast<int>(std::count(vertex_split.begin(), vertex_split.end(), 1));
  return corner_vertex;
}

std::vector<Face> faces_from_corners(const std::vector<int>& corner_vertex) {
  std::vector<Face> faces(corner_vertex.size() / 3);
  for (size_t f = 0; f < faces.size(); ++f)
    faces[f] = {corner_vertex[3 * f], corner_vertex[3 * f + 1], corner_vertex[3 * f + 2]};
  return faces;
}

void orient_components(std::vector<Face>& faces, Gluing& gluing, RepairReport& report,
                       const std::function<void(const std::vector<Face>&, const Gluing&)>& before_first_cut) {
  const int n = static_cast<int>(faces.size());
  std::vector<int> flip(n, kNone);
  bool any_cut = false;
  for (int seed = 0; seed < n; ++seed) {
    if (flip[seed] != kNone) continue;
    std::vector<int> component{seed};
    flip[seed] = 0;
    int cuts = 0;
    for (size_t head = 0; head < component.size(); ++head) {
      const int f = component[head];
      for (int k = 0; k < 3; ++k) {
        const int g = gluing.glue[f][k];
        if (g == kNone) continue;
        int j = 0;
        while (j < 3 && !(gluing.glue[g][j] == f && Gluing::same_edge(faces[f], k, faces[g], j))) ++j;
        if (j == 3) continue;  // unreachable: the gluing is symmetric
        const int wanted = flip[f] ^ (same_direction(faces[f], k, faces[g], j) ? 1 : 0);
        if (flip[g] == kNone) {
          flip[g] = wanted;
          component.push_back(g);
        } else if (flip[g] != wanted) {
          if (before_first_cut && !any_cut) before_first_cut(faces, gluing);
          any_cut = true;
          gluing.cut(faces, f, k);
          ++cuts;
        }
      }
    }
    int flipped = 0;
    for (int f : component) flipped += flip[f];
    const bool invert = 2 * flipped > static_cast<int>(component.size());
    for (int f : component) {
      if ((flip[f] != 0) != invert) {
        std::swap(faces[f][1], faces[f][2]);
        // Edge k runs from corner k to k+1: swapping corners 1 and 2 maps edge 0 to edge 2 and
        // keeps edge 1.
        std::swap(gluing.glue[f][0], gluing.glue[f][2]);
        ++report.flipped_faces;
      }
    }
    if (cuts > 0) {
      ++report.non_orientable_components;
      report.orientation_cut_edges += cuts;
    }
  }
}

int cut_loose_unpaired_faces(const std::vector<Face>& split_faces, const std::vector<Face>& faces, Gluing& gluing) {
  std::vector<int> loose;
  for_each_edge_group(split_faces, [&](const EdgeUse* begin, const EdgeUse* end) {
    if (end - begin < 2) return;
    for (const EdgeUse* u = begin; u != end; ++u) {
      const int partner = gluing.glue[u->face][u->corner];
      bool paired = false;
      for (const EdgeUse* w = begin; w != end; ++w) paired |= (w != u && w->face == partner);
      // Keep one glued pair; everything else on the edge goes.
      if (!paired || (end - begin > 2 && u != begin && u->face != gluing.glue[begin->face][begin->corner]))
        loose.push_back(u->face);
    }
  });
  std::sort(loose.begin(), loose.end());
  loose.erase(std::unique(loose.begin(), loose.end()), loose.end());
  for (int f : loose)
    for (int k = 0; k < 3; ++k) gluing.cut(faces, f, k);
  return static_cast<int>(loose.size());
}

}  // namespace fa::gluing
