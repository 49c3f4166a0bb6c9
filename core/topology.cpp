#include "core/topology.hpp"

#include <algorithm>
#include <numeric>

#include "core/union_find.hpp"

namespace fa {
namespace {

// A CSR from `emit_all(emit)`, which calls emit(row, item) for every item and is run twice: once
// to count the rows, once to place the items, so no list of pairs is ever stored. Items within a
// row keep the order they were emitted in.
template <class EmitAll>
Csr make_csr(int rows, const EmitAll& emit_all) {
  Csr csr;
  csr.offsets.assign(rows + 1, 0);
  emit_all([&](int row, int) { ++csr.offsets[row + 1]; });
  std::partial_sum(csr.offsets.begin(), csr.offsets.end(), csr.offsets.begin());
  csr.list.resize(csr.offsets.back());
  std::vector<int> fill(csr.offsets.begin(), csr.offsets.end() - 1);
  emit_all([&](int row, int item) { csr.list[fill[row]++] = item; });
  return csr;
}

}  // namespace

int Topology::find_edge(int a, int b) const {
  const std::span<const int> neighbors = vertex_neighbors.row(a);
  const auto it = std::lower_bound(neighbors.begin(), neighbors.end(), b);
  if (it == neighbors.end() || *it != b) return -1;
  return vertex_edges.list[vertex_edges.offsets[a] + (it - neighbors.begin())];
}

namespace {

// Every corner edge of the faces `face_at(i)`, i < count, grouped as sorted_half_edges says: a
// counting sort by lo keeps the (face, corner) order they are made in, and the short run of each
// lo is then sorted stably by hi (insertion sort). Linear time, where a comparison sort of all
// half-edges was most of the cost of building the topology.
template <typename FaceAt>
std::vector<HalfEdgeKey> group_half_edges(const Mesh& mesh, size_t count, FaceAt face_at) {
  const int nv = mesh.num_vertices();
  std::vector<HalfEdgeKey> half_edges(3 * count);
  std::vector<int> start(nv + 1, 0);
  for (size_t i = 0; i < count; ++i) {
    const Face& face = mesh.faces[face_at(i)];
    for (int k = 0; k < 3; ++k) ++start[std::min(face[k], face[(k + 1) % 3]) + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (size_t i = 0; i < count; ++i) {
    const int f = face_at(i);
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces[f][k];
      const int b = mesh.faces[f][(k + 1) % 3];
      const int lo = std::min(a, b);
      half_edges[fill[lo]++] = {lo, std::max(a, b), f, k};
    }
  }
  for (int v = 0; v < nv; ++v)  // insertion sort: stable, and the runs are a few elements long
    for (int i = start[v] + 1; i < start[v + 1]; ++i) {
      const HalfEdgeKey h = half_edges[i];
      int j = i;
      for (; j > start[v] && half_edges[j - 1].hi > h.hi; --j) half_edges[j] = half_edges[j - 1];
      half_edges[j] = h;
    }
  return half_edges;
}

}  // namespace

std::vector<HalfEdgeKey> sorted_half_edges(const Mesh& mesh) {
  return group_half_edges(mesh, mesh.faces.size(), [](size_t i) { return static_cast<int>(i); });
}

std::vector<HalfEdgeKey> sorted_half_edges(const Mesh& mesh, std::span<const int> faces) {
  return group_half_edges(mesh, faces.size(), [&](size_t i) { return faces[i]; });
}

Topology build_topology(const Mesh& mesh) {
  Topology topo;
  const int nv = mesh.num_vertices();
  const int nf = mesh.num_faces();

  const std::vector<HalfEdgeKey> half_edges = sorted_half_edges(mesh);

  topo.face_edges.assign(nf, {-1, -1, -1});
  topo.face_neighbors.assign(nf, {-1, -1, -1});
  // Edges come out in (lo, hi) order and each edge's faces in half-edge order, so edge_faces is
  // written row after row.
  topo.edges.reserve(half_edges.size() / 2 + 1);
  topo.edge_faces.offsets.reserve(half_edges.size() / 2 + 2);
  topo.edge_faces.offsets.push_back(0);
  topo.edge_faces.list.reserve(half_edges.size());
  for (size_t i = 0; i < half_edges.size();) {
    size_t j = i;
    while (j < half_edges.size() && half_edges[j].lo == half_edges[i].lo &&
           half_edges[j].hi == half_edges[i].hi)
      ++j;
    const int e = static_cast<int>(topo.edges.size());
    topo.edges.push_back({half_edges[i].lo, half_edges[i].hi});
    for (size_t k = i; k < j; ++k) {
      topo.face_edges[half_edges[k].face][half_edges[k].corner] = e;
      topo.edge_faces.list.push_back(half_edges[k].face);
    }
    topo.edge_faces.offsets.push_back(static_cast<int>(topo.edge_faces.list.size()));
    if (j - i == 2) {
      const HalfEdgeKey& x = half_edges[i];
      const HalfEdgeKey& y = half_edges[i + 1];
      topo.face_neighbors[x.face][x.corner] = y.face;
      topo.face_neighbors[y.face][y.corner] = x.face;
    }
    i = j;
  }
  const int ne = topo.num_edges();

  topo.vertex_faces = make_csr(nv, [&](auto&& emit) {
    for (int f = 0; f < nf; ++f)
      for (int v : mesh.faces[f]) emit(v, f);
  });

  // Listing every edge under both ends in edge order sorts each row by neighbour: the edges with v
  // as their higher end (neighbours below v, ascending) all precede those with v as their lower
  // end (neighbours above v, ascending), as edges are sorted by (lo, hi).
  topo.vertex_edges = make_csr(nv, [&](auto&& emit) {
    for (int e = 0; e < ne; ++e) {
      emit(topo.edges[e][0], e);
      emit(topo.edges[e][1], e);
    }
  });
  topo.vertex_neighbors.offsets = topo.vertex_edges.offsets;
  topo.vertex_neighbors.list.resize(topo.vertex_edges.list.size());
  for (int v = 0; v < nv; ++v)
    for (int i = topo.vertex_edges.offsets[v]; i < topo.vertex_edges.offsets[v + 1]; ++i)
      topo.vertex_neighbors.list[i] = topo.other_vertex(topo.vertex_edges.list[i], v);
  return topo;
}

std::vector<std::vector<int>> boundary_loops(const Mesh& mesh, const Topology& topo) {
  // Directed boundary half-edges a→b, in face and corner order.
  std::vector<std::array<int, 2>> starts;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (topo.is_boundary_edge(topo.face_edges[f][k])) starts.push_back({mesh.faces[f][k], mesh.faces[f][(k + 1) % 3]});
  return chain_boundary_loops(mesh.num_vertices(), starts);
}

std::vector<std::vector<int>> chain_boundary_loops(int num_vertices, std::span<const std::array<int, 2>> starts) {
  const Csr outgoing = make_csr(num_vertices, [&](auto&& emit) {
    for (size_t i = 0; i < starts.size(); ++i) emit(starts[i][0], static_cast<int>(i));
  });
  std::vector<char> used(starts.size(), 0);
  std::vector<std::vector<int>> loops;
  for (size_t first = 0; first < starts.size(); ++first) {
    if (used[first]) continue;
    std::vector<int> loop;
    int current = static_cast<int>(first);
    while (current >= 0 && !used[current]) {
      used[current] = 1;
      loop.push_back(starts[current][0]);
      const int next_vertex = starts[current][1];
      current = -1;
      for (int candidate : outgoing.row(next_vertex))
        if (!used[candidate]) {
          current = candidate;
          break;
        }
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

ComponentLabels connected_components(const Mesh& mesh) {
  UnionFind sets(static_cast<int>(mesh.positions.size()));
  for (const Face& t : mesh.faces) {
    sets.unite(t[0], t[1]);
    sets.unite(t[0], t[2]);
  }
  ComponentLabels labels;
  labels.face_component.assign(mesh.faces.size(), -1);
  std::vector<int> root_label(mesh.positions.size(), -1);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const int root = sets.find(mesh.faces[f][0]);
    if (root_label[root] < 0) root_label[root] = labels.count++;
    labels.face_component[f] = root_label[root];
  }
  return labels;
}

std::vector<ComponentInfo> component_info(const Mesh& mesh) {
  return component_info(mesh, build_topology(mesh), connected_components(mesh));
}

std::vector<ComponentInfo> component_info(const Mesh& mesh, const Topology& topology, const ComponentLabels& labels) {
  std::vector<ComponentInfo> info(labels.count);
  for (int f = 0; f < mesh.num_faces(); ++f) ++info[labels.face_component[f]].faces;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (topology.vertex_faces.row_size(v) > 0) ++info[labels.face_component[topology.vertex_faces.row(v)[0]]].vertices;
  for (int e = 0; e < topology.num_edges(); ++e) ++info[labels.face_component[topology.edge_faces.row(e)[0]]].edges;
  for (const std::vector<int>& loop : boundary_loops(mesh, topology))
    ++info[labels.face_component[topology.vertex_faces.row(loop.front())[0]]].boundary_loops;
  for (ComponentInfo& ci : info) {
    ci.euler_characteristic = ci.vertices - ci.edges + ci.faces;
    ci.genus = (2 - ci.euler_characteristic - ci.boundary_loops) / 2;
  }
  return info;
}

int euler_characteristic(const Mesh& mesh) {
  std::vector<char> referenced(mesh.positions.size(), 0);
  for (const Face& t : mesh.faces)
    for (int v : t) referenced[v] = 1;
  const int v = static_cast<int>(std::count(referenced.begin(), referenced.end(), 1));
  return v - build_topology(mesh).num_edges() + mesh.num_faces();
}

std::string disk_defect(const Mesh& mesh, const Topology& topology, std::vector<int>* loop) {
  if (mesh.num_faces() == 0) return "has no faces";
  for (int e = 0; e < topology.num_edges(); ++e)
    if (!topology.is_manifold_edge(e))
      return "is not a disk: edge " + std::to_string(topology.edges[e][0]) + "-" +
             std::to_string(topology.edges[e][1]) + " is non-manifold";
  // Two faces sharing an edge must traverse it in opposite directions.
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = topology.face_neighbors[f][k];
      if (g < 0) continue;
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      for (int j = 0; j < 3; ++j)
        if (mesh.faces[g][j] == a && mesh.faces[g][(j + 1) % 3] == b)
          return "is not orientable as given: faces " + std::to_string(f) + " and " + std::to_string(g) +
                 " traverse an edge in the same direction";
    }
  if (connected_components(mesh).count != 1) return "is not a disk: it is not connected";
  std::vector<char> seen(mesh.num_vertices(), 0);
  for (const Face& t : mesh.faces)
    for (int v : t) seen[v] = 1;
  const int chi = static_cast<int>(std::count(seen.begin(), seen.end(), 1)) - topology.num_edges() + mesh.num_faces();
  std::vector<std::vector<int>> loops = boundary_loops(mesh, topology);
  if (chi != 1 || loops.size() != 1)
    return "is not a disk: Euler characteristic " + std::to_string(chi) + ", " + std::to_string(loops.size()) +
           " boundary loops (a disk has 1 and 1)";
  std::fill(seen.begin(), seen.end(), 0);
  for (int v : loops[0]) {
    if (seen[v]) return "is not a disk: its boundary touches itself at vertex " + std::to_string(v);
    seen[v] = 1;
  }
  if (loops[0].size() < 3) return "has a boundary of fewer than 3 vertices";
  if (loop) *loop = std::move(loops[0]);
  return {};
}

bool is_topological_disk(const Mesh& mesh) { return disk_defect(mesh, build_topology(mesh)).empty(); }

Submesh extract_submesh(const Mesh& mesh, std::span<const int> faces) {
  Submesh sub;
  std::vector<int> new_index(mesh.positions.size(), -1);
  sub.mesh.faces.reserve(faces.size());
  sub.face_source.assign(faces.begin(), faces.end());
  for (int f : faces) {
    Face t;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces[f][k];
      if (new_index[v] < 0) {
        new_index[v] = static_cast<int>(sub.vertex_source.size());
        sub.vertex_source.push_back(v);
        sub.mesh.positions.push_back(mesh.positions[v]);
      }
      t[k] = new_index[v];
    }
    sub.mesh.faces.push_back(t);
  }
  return sub;
}

void breadth_first_vertex_order(const Topology& topology, int num_vertices, std::vector<int>& order,
                                std::vector<int>& rank) {
  rank.assign(num_vertices, -1);
  order.clear();
  order.reserve(num_vertices);
  for (int root = 0; root < num_vertices; ++root) {
    if (rank[root] >= 0) continue;
    rank[root] = static_cast<int>(order.size());
    order.push_back(root);
    for (size_t next = order.size() - 1; next < order.size(); ++next)
      for (const int w : topology.vertex_neighbors.row(order[next]))
        if (rank[w] < 0) {
          rank[w] = static_cast<int>(order.size());
          order.push_back(w);
        }
  }
}

}  // namespace fa
