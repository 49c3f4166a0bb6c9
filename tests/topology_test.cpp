#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numbers>

#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "core/union_find.hpp"

namespace fa {
namespace {

struct Expected {
  const char* name;
  Mesh mesh;
  int euler, genus, loops;
};

TEST(Topology, GeneratedShapesHaveExactFigures) {
  const std::vector<Expected> cases = {
      {"grid", shapes::grid(7, 5), 1, 0, 1},
      {"disk", shapes::disk(4, 12), 1, 0, 1},
      {"cube", shapes::cube(3), 2, 0, 0},
      {"icosphere", shapes::icosphere(2), 2, 0, 0},
      {"ellipsoid", shapes::ellipsoid(1.0, 2.0, 0.5, 2), 2, 0, 0},
      {"uv_sphere", shapes::uv_sphere(8, 12), 2, 0, 0},
      {"torus", shapes::torus(2.0, 0.5, 24, 12), 0, 1, 0},
      {"cylinder", shapes::open_cylinder(1.0, 2.0, 16, 4), 0, 0, 2},
      {"cone", shapes::open_cone(1.0, 2.0, 16, 4), 1, 0, 1},
  };
  for (const Expected& c : cases) {
    SCOPED_TRACE(c.name);
    const std::vector<ComponentInfo> info = component_info(c.mesh);
    ASSERT_EQ(info.size(), 1u);
    EXPECT_EQ(info[0].euler_characteristic, c.euler);
    EXPECT_EQ(info[0].genus, c.genus);
    EXPECT_EQ(info[0].boundary_loops, c.loops);
    const Topology topo = build_topology(c.mesh);
    for (int e = 0; e < topo.num_edges(); ++e) EXPECT_TRUE(topo.is_manifold_edge(e));
  }
}

TEST(Topology, ClosedShapesAreOrientedOutward) {
  EXPECT_GT(signed_volume(shapes::cube(2)), 7.9);
  EXPECT_GT(signed_volume(shapes::icosphere(3)), 4.0);
  // 4/3 π a b c, less what the inscribed polyhedron misses.
  EXPECT_NEAR(signed_volume(shapes::ellipsoid(1.0, 2.0, 0.5, 4)), 4.0 / 3.0 * std::numbers::pi, 0.02);
  EXPECT_GT(signed_volume(shapes::uv_sphere(16, 32)), 4.0);
  EXPECT_GT(signed_volume(shapes::torus(2.0, 0.5, 32, 16)), 9.0);
}

TEST(Topology, NeighboursAndEdgesAgree) {
  const Mesh mesh = shapes::icosphere(1);
  const Topology topo = build_topology(mesh);
  EXPECT_EQ(topo.num_edges(), 120);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_EQ(topo.vertex_neighbors.row_size(v), topo.vertex_faces.row_size(v));  // closed manifold
    for (int u : topo.vertex_neighbors.row(v)) {
      const int e = topo.find_edge(v, u);
      ASSERT_GE(e, 0);
      EXPECT_EQ(topo.other_vertex(e, v), u);
    }
  }
  EXPECT_EQ(topo.find_edge(0, 0), -1);
}

TEST(Topology, SortedHalfEdgesFollowTheEdgeNumbering) {
  const Mesh mesh = shapes::icosphere(2);
  const Topology topology = build_topology(mesh);
  const std::vector<HalfEdgeKey> half_edges = sorted_half_edges(mesh);
  ASSERT_EQ(half_edges.size(), 3 * mesh.faces.size());
  // Closed: each edge twice, in edge order, its faces as edge_faces lists them.
  for (int e = 0; e < topology.num_edges(); ++e)
    for (int i = 0; i < 2; ++i) {
      const HalfEdgeKey& h = half_edges[2 * e + i];
      EXPECT_EQ(h.lo, topology.edges[e][0]);
      EXPECT_EQ(h.hi, topology.edges[e][1]);
      EXPECT_EQ(h.face, topology.edge_faces.row(e)[i]);
      EXPECT_EQ(topology.face_edges[h.face][h.corner], e);
    }
  // A subset: only its faces' corners, grouped the same way, within an edge in list order. Face 0
  // between two of its neighbours, listed so that the two shared edges see opposite face orders.
  const std::vector<int> subset = {topology.face_neighbors[0][1], 0, topology.face_neighbors[0][0]};
  const std::vector<HalfEdgeKey> some = sorted_half_edges(mesh, subset);
  ASSERT_EQ(some.size(), 9u);
  const auto place = [&](int face) { return std::find(subset.begin(), subset.end(), face) - subset.begin(); };
  int shared = 0;
  for (size_t i = 0; i + 1 < some.size(); ++i) {
    EXPECT_TRUE(std::make_pair(some[i].lo, some[i].hi) <= std::make_pair(some[i + 1].lo, some[i + 1].hi));
    if (some[i].lo == some[i + 1].lo && some[i].hi == some[i + 1].hi) {
      ++shared;
      EXPECT_LT(place(some[i].face), place(some[i + 1].face));
    }
  }
  EXPECT_EQ(shared, 2);
  for (const HalfEdgeKey& h : some) {
    EXPECT_TRUE(std::find(subset.begin(), subset.end(), h.face) != subset.end());
    const Face& face = mesh.faces[h.face];
    EXPECT_EQ(std::minmax(face[h.corner], face[(h.corner + 1) % 3]), std::minmax(h.lo, h.hi));
  }
}

TEST(Topology, BoundaryLoopsFollowFaceOrientation) {
  const Mesh mesh = shapes::grid(3, 2);
  const Topology topo = build_topology(mesh);
  const auto loops = boundary_loops(mesh, topo);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 10u);
  // Counter-clockwise faces give a counter-clockwise outer boundary: positive signed area.
  double area = 0.0;
  for (size_t i = 0; i < loops[0].size(); ++i) {
    const Vec3& a = mesh.positions[loops[0][i]];
    const Vec3& b = mesh.positions[loops[0][(i + 1) % loops[0].size()]];
    area += 0.5 * (a.x() * b.y() - b.x() * a.y());
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
}

TEST(Topology, ComponentsAndSubmeshes) {
  Mesh two = shapes::cube(1);
  const Mesh other = shapes::icosphere(0);
  const int offset = two.num_vertices();
  for (const Vec3& p : other.positions) two.positions.push_back(p + Vec3(5, 0, 0));
  for (const Face& t : other.faces) two.faces.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const ComponentLabels labels = connected_components(two);
  EXPECT_EQ(labels.count, 2);
  EXPECT_EQ(labels.face_component.front(), 0);
  EXPECT_EQ(labels.face_component.back(), 1);
  std::vector<int> faces;
  for (int f = 0; f < two.num_faces(); ++f)
    if (labels.face_component[f] == 1) faces.push_back(f);
  const Submesh sub = extract_submesh(two, faces);
  EXPECT_EQ(sub.mesh.num_vertices(), 12);
  EXPECT_EQ(sub.mesh.num_faces(), 20);
  EXPECT_EQ(euler_characteristic(sub.mesh), 2);
  for (int v = 0; v < sub.mesh.num_vertices(); ++v)
    EXPECT_EQ(sub.mesh.positions[v], two.positions[sub.vertex_source[v]]);
}

// Meshes that exercise every branch of build_topology: two components, a non-manifold edge of
// three faces, a face with a repeated corner, an isolated vertex, a boundary.
std::vector<std::pair<const char*, Mesh>> messy_meshes() {
  std::vector<std::pair<const char*, Mesh>> meshes = {
      {"torus", shapes::torus(2.0, 0.5, 12, 8)}, {"grid", shapes::grid(6, 4)}, {"cylinder", shapes::open_cylinder(1.0, 2.0, 9, 3)}};
  Mesh messy = shapes::icosphere(1);
  const Mesh grid = shapes::grid(3, 3);
  const int offset = messy.num_vertices();
  for (const Vec3& p : grid.positions) messy.positions.push_back(p + Vec3(4, 0, 0));
  for (const Face& t : grid.faces) messy.faces.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const int fin = messy.num_vertices();
  messy.positions.push_back(Vec3(0, 0, 3));
  messy.positions.push_back(Vec3(9, 9, 9));  // isolated
  messy.faces.push_back({messy.faces[0][0], messy.faces[0][1], fin});  // a third face on an edge
  messy.faces.push_back({offset, offset, offset + 1});                  // a repeated corner
  meshes.emplace_back("messy", std::move(messy));
  return meshes;
}

// The topology as the definition reads: every half-edge sorted by (lo, hi, face, corner) with a
// comparison sort, and every vertex's neighbours sorted afterwards.
Topology reference_topology(const Mesh& mesh) {
  std::vector<std::array<int, 4>> half;  // lo, hi, face, corner
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), f, k});
    }
  std::sort(half.begin(), half.end());
  Topology topo;
  topo.face_edges.assign(mesh.num_faces(), {-1, -1, -1});
  topo.face_neighbors.assign(mesh.num_faces(), {-1, -1, -1});
  std::vector<std::vector<int>> edge_faces, vertex_faces(mesh.num_vertices()), vertex_edges(mesh.num_vertices());
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && half[j][0] == half[i][0] && half[j][1] == half[i][1]) ++j;
    const int e = topo.num_edges();
    topo.edges.push_back({half[i][0], half[i][1]});
    edge_faces.emplace_back();
    for (size_t k = i; k < j; ++k) {
      topo.face_edges[half[k][2]][half[k][3]] = e;
      edge_faces.back().push_back(half[k][2]);
    }
    if (j - i == 2) {
      topo.face_neighbors[half[i][2]][half[i][3]] = half[i + 1][2];
      topo.face_neighbors[half[i + 1][2]][half[i + 1][3]] = half[i][2];
    }
    vertex_edges[half[i][0]].push_back(e);
    vertex_edges[half[i][1]].push_back(e);
    i = j;
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int v : mesh.faces[f]) vertex_faces[v].push_back(f);
  const auto to_csr = [](const std::vector<std::vector<int>>& rows) {
    Csr csr;
    csr.offsets.push_back(0);
    for (const std::vector<int>& row : rows) {
      csr.list.insert(csr.list.end(), row.begin(), row.end());
      csr.offsets.push_back(static_cast<int>(csr.list.size()));
    }
    return csr;
  };
  for (int v = 0; v < mesh.num_vertices(); ++v)
    std::stable_sort(vertex_edges[v].begin(), vertex_edges[v].end(),
                     [&](int a, int b) { return topo.other_vertex(a, v) < topo.other_vertex(b, v); });
  std::vector<std::vector<int>> neighbors(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v)
    for (int e : vertex_edges[v]) neighbors[v].push_back(topo.other_vertex(e, v));
  topo.edge_faces = to_csr(edge_faces);
  topo.vertex_faces = to_csr(vertex_faces);
  topo.vertex_edges = to_csr(vertex_edges);
  topo.vertex_neighbors = to_csr(neighbors);
  return topo;
}

void expect_same_csr(const Csr& a, const Csr& b) {
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.list, b.list);
}

// build_topology fills its CSRs in emission order and relies on that order being sorted already.
TEST(Topology, BuildTopologyMatchesTheSortedDefinition) {
  for (const auto& [name, mesh] : messy_meshes()) {
    SCOPED_TRACE(name);
    const Topology topo = build_topology(mesh), expected = reference_topology(mesh);
    EXPECT_EQ(topo.edges, expected.edges);
    EXPECT_EQ(topo.face_edges, expected.face_edges);
    EXPECT_EQ(topo.face_neighbors, expected.face_neighbors);
    expect_same_csr(topo.edge_faces, expected.edge_faces);
    expect_same_csr(topo.vertex_faces, expected.vertex_faces);
    expect_same_csr(topo.vertex_edges, expected.vertex_edges);
    expect_same_csr(topo.vertex_neighbors, expected.vertex_neighbors);
  }
}

// component_info counts per label on the whole mesh's topology; the figures must be those of each
// component extracted and built on its own.
TEST(Topology, ComponentInfoMatchesExtractedComponents) {
  for (const auto& [name, mesh] : messy_meshes()) {
    SCOPED_TRACE(name);
    const ComponentLabels labels = connected_components(mesh);
    const std::vector<ComponentInfo> info = component_info(mesh);
    ASSERT_EQ(static_cast<int>(info.size()), labels.count);
    for (int c = 0; c < labels.count; ++c) {
      std::vector<int> faces;
      for (int f = 0; f < mesh.num_faces(); ++f)
        if (labels.face_component[f] == c) faces.push_back(f);
      const Submesh sub = extract_submesh(mesh, faces);
      const Topology topo = build_topology(sub.mesh);
      EXPECT_EQ(info[c].vertices, sub.mesh.num_vertices());
      EXPECT_EQ(info[c].edges, topo.num_edges());
      EXPECT_EQ(info[c].faces, sub.mesh.num_faces());
      EXPECT_EQ(info[c].boundary_loops, static_cast<int>(boundary_loops(sub.mesh, topo).size()));
      EXPECT_EQ(info[c].euler_characteristic, sub.mesh.num_vertices() - topo.num_edges() + sub.mesh.num_faces());
    }
  }
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

// One definition of a disk serves segmenters and parameterizers: two triangles meeting at a vertex
// have chi = 1 and one boundary loop, but the loop passes the shared vertex twice (a pinch).
TEST(Topology, DiskDefectNamesWhatIsNotADisk) {
  EXPECT_EQ(disk_defect(shapes::grid(3, 2), build_topology(shapes::grid(3, 2))), "");
  EXPECT_TRUE(is_topological_disk(shapes::grid(1, 1)));
  Mesh bowtie;
  bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  bowtie.faces = {{0, 1, 2}, {0, 3, 4}};
  const std::string pinch = disk_defect(bowtie, build_topology(bowtie));
  EXPECT_NE(pinch.find("touches itself at vertex 0"), std::string::npos) << pinch;
  EXPECT_FALSE(is_topological_disk(bowtie));
  Mesh misoriented = shapes::grid(1, 1);
  std::swap(misoriented.faces[1][0], misoriented.faces[1][1]);
  EXPECT_NE(disk_defect(misoriented, build_topology(misoriented)).find("not orientable"), std::string::npos);
  EXPECT_FALSE(is_topological_disk(shapes::uv_sphere(8, 6)));
  Mesh annulus = shapes::grid(3, 3);
  annulus.faces.erase(annulus.faces.begin() + 8, annulus.faces.begin() + 10);  // the centre cell
  EXPECT_NE(disk_defect(annulus, build_topology(annulus)).find("2 boundary loops"), std::string::npos);
  EXPECT_EQ(disk_defect(Mesh{}, build_topology(Mesh{})), "has no faces");
}

TEST(UnionFind, MergesSetsAndKeepsTheSmallestRoot) {
  UnionFind sets(6);
  EXPECT_TRUE(sets.unite(4, 2));
  EXPECT_TRUE(sets.unite(5, 4));
  EXPECT_FALSE(sets.unite(2, 5));
  EXPECT_EQ(sets.find(5), 2);
  EXPECT_EQ(sets.find(4), 2);
  EXPECT_EQ(sets.find(0), 0);
  EXPECT_NE(sets.find(1), sets.find(3));
  sets.reset(3);
  EXPECT_EQ(sets.find(2), 2);
}

}  // namespace
}  // namespace fa
