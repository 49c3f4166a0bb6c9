#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/agd.hpp"
#include "core/errors.hpp"
#include "core/reeb_graph.hpp"
#include "core/shapes.hpp"
#include "core/shapes_genus.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "tests/genus_meshes.hpp"

namespace fa {
namespace {

// A positive smooth function: 1 + the coordinate along `axis`, shifted so its minimum is 1.
std::vector<double> height(const Mesh& mesh, const Vec3& axis) {
  std::vector<double> values;
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& p : mesh.positions) lowest = std::min(lowest, p.dot(axis));
  for (const Vec3& p : mesh.positions) values.push_back(1.0 + p.dot(axis) - lowest);
  return values;
}

std::vector<double> distance_from(const Mesh& mesh, const Vec3& point) {
  std::vector<double> values;
  for (const Vec3& p : mesh.positions) values.push_back(1.0 + (p - point).norm());
  return values;
}

void expect_equation_7(const ReebGraph& graph, int genus) {
  EXPECT_EQ(graph.count(CriticalKind::Minimum), 1);
  EXPECT_EQ(graph.count(CriticalKind::MergingSaddle), genus);
  EXPECT_EQ(graph.count(CriticalKind::Maximum) - graph.count(CriticalKind::SplittingSaddle) +
                graph.count(CriticalKind::MergingSaddle) + graph.count(CriticalKind::Minimum),
            2);
}

// Structure every graph must have: a node per critical face, arcs from earlier to later nodes
// whose paths run from the parent's triangle to the child's along mesh edges, and every regular
// face on exactly one arc.
void expect_well_formed(const Mesh& mesh, const ReebGraph& graph) {
  const Topology topo = build_topology(mesh);
  ASSERT_EQ(static_cast<int>(graph.visit_order.size()), mesh.num_faces());
  int critical = 0;
  for (CriticalKind kind : graph.face_kind) critical += kind != CriticalKind::Regular;
  EXPECT_EQ(critical, static_cast<int>(graph.nodes.size()));
  std::vector<int> regular_seen(mesh.num_faces(), 0);
  for (const ReebArc& arc : graph.arcs) {
    ASSERT_GE(arc.parent, 0);
    ASSERT_GE(arc.child, 0);
    EXPECT_LT(graph.nodes[arc.parent].visit, graph.nodes[arc.child].visit);
    for (int f : arc.faces) ++regular_seen[f];
    ASSERT_FALSE(arc.path.empty());
    const auto in_face = [&](int v, int f) {
      return std::find(mesh.faces[f].begin(), mesh.faces[f].end(), v) != mesh.faces[f].end();
    };
    EXPECT_TRUE(in_face(arc.path.front(), graph.nodes[arc.parent].face));
    EXPECT_TRUE(in_face(arc.path.back(), graph.nodes[arc.child].face));
    for (size_t i = 0; i + 1 < arc.path.size(); ++i) EXPECT_GE(topo.find_edge(arc.path[i], arc.path[i + 1]), 0);
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
    EXPECT_EQ(regular_seen[f], graph.face_kind[f] == CriticalKind::Regular ? 1 : 0) << f;
  for (const ReebNode& node : graph.nodes) {
    const size_t parents = node.kind == CriticalKind::Minimum ? 0 : node.kind == CriticalKind::MergingSaddle ? 2 : 1;
    const size_t children = node.kind == CriticalKind::Maximum ? 0 : node.kind == CriticalKind::SplittingSaddle ? 2 : 1;
    EXPECT_EQ(node.in_arcs.size(), parents) << critical_kind_name(node.kind);
    EXPECT_EQ(node.out_arcs.size(), children) << critical_kind_name(node.kind);
  }
}

struct Surface {
  const char* name;
  Mesh mesh;
  int genus;
};

std::vector<Surface> generated_surfaces() {
  return {{"icosphere", shapes::icosphere(3), 0},
          {"torus", shapes::torus(2.0, 0.6, 48, 24), 1},
          {"double_torus", shapes::double_torus(6), 2},
          {"genus3_plate", shapes::genus3_plate(4), 3}};
}

TEST(ReebGraph, Equation7OnGeneratedSurfaces) {
  for (const Surface& s : generated_surfaces())
    for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(0.3, 0.9, 0.3).normalized(), Vec3(0, 0, 1)})
      for (double alpha : {1.0, 1.1, 1.5}) {
        SCOPED_TRACE(std::string(s.name) + " alpha " + std::to_string(alpha));
        ReebGraphOptions options;
        options.alpha = alpha;
        const ReebGraph by_height = build_reeb_graph(s.mesh, height(s.mesh, axis), options);
        expect_equation_7(by_height, s.genus);
        expect_well_formed(s.mesh, by_height);
        const ReebGraph by_distance = build_reeb_graph(s.mesh, distance_from(s.mesh, s.mesh.positions[7] + axis), options);
        expect_equation_7(by_distance, s.genus);
        expect_well_formed(s.mesh, by_distance);
      }
}

// Noise and plateaus make the front touch itself at single vertices all the time (hundreds of
// saddles); eq. 7 must still hold exactly. Seed 0 is the constant function (ties by face index).
TEST(ReebGraph, Equation7UnderNoiseAndPlateaus) {
  for (const Surface& s : generated_surfaces())
    for (unsigned seed = 0; seed < 3; ++seed)
      for (double alpha : {1.0, 1.1, 1.5}) {
        SCOPED_TRACE(std::string(s.name) + " seed " + std::to_string(seed) + " alpha " + std::to_string(alpha));
        std::mt19937 rng(seed);
        std::vector<double> values(s.mesh.num_vertices(), 1.0);
        if (seed > 0)
          for (double& v : values) v = 1.0 + rng() / 4294967296.0;
        ReebGraphOptions options;
        options.alpha = alpha;
        const ReebGraph graph = build_reeb_graph(s.mesh, values, options);
        expect_equation_7(graph, s.genus);
        expect_well_formed(s.mesh, graph);
        if (seed > 0 && alpha == 1.0) {
          EXPECT_GT(graph.count(CriticalKind::SplittingSaddle), 20);
        }
      }
}

// Height along a horizontal axis of a torus gives the classic picture: one minimum, one splitting
// and one merging saddle, one maximum. Without the filter, the fan of triangles around the top
// vertex is added out of order and leaves spurious split/maximum pairs; α = 1.1 removes them.
TEST(ReebGraph, HorizontalTorusHasTheClassicGraph) {
  const Mesh torus = shapes::torus(2.0, 0.6, 64, 32);
  const ReebGraph graph = build_reeb_graph(torus, height(torus, Vec3(1, 0, 0)));
  EXPECT_EQ(graph.count(CriticalKind::Minimum), 1);
  EXPECT_EQ(graph.count(CriticalKind::SplittingSaddle), 1);
  EXPECT_EQ(graph.count(CriticalKind::MergingSaddle), 1);
  EXPECT_EQ(graph.count(CriticalKind::Maximum), 1);
  // The saddles sit on the inner rim (|x| < R), the extrema on the outer one.
  for (const ReebNode& node : graph.nodes) {
    const bool saddle = node.kind == CriticalKind::SplittingSaddle || node.kind == CriticalKind::MergingSaddle;
    EXPECT_NEAR(std::abs(node.position.x()), saddle ? 1.4 : 2.6, 0.1) << critical_kind_name(node.kind);
  }
}

TEST(ReebGraph, RejectsOpenAndNonManifoldSurfaces) {
  const Mesh grid = shapes::grid(3, 3);
  EXPECT_THROW(build_reeb_graph(grid, height(grid, Vec3(1, 0, 0))), TopologyError);
  Mesh two_spheres = shapes::icosphere(1);
  const Mesh other = shapes::icosphere(1);
  const int offset = two_spheres.num_vertices();
  for (const Vec3& p : other.positions) two_spheres.positions.push_back(p + Vec3(2, 0, 0));
  for (Face t : other.faces) {
    for (int& v : t) v = v == 0 ? 0 : v + offset;  // glued at vertex 0: a non-manifold vertex
    two_spheres.faces.push_back(t);
  }
  try {
    build_reeb_graph(two_spheres, height(two_spheres, Vec3(1, 0, 0)));
    FAIL() << "expected a TopologyError";
  } catch (const TopologyError& e) {
    EXPECT_NE(std::string(e.what()).find("component 0"), std::string::npos) << e.what();
  }
  const Mesh sphere = shapes::icosphere(1);
  EXPECT_THROW(build_reeb_graph(sphere, std::vector<double>(3, 1.0)), InputError);
}

TEST(ReebGraph, EveryComponentGetsItsOwnMinimum) {
  Mesh both = shapes::torus(2.0, 0.6, 32, 16);
  const Mesh sphere = shapes::icosphere(2);
  const int offset = both.num_vertices();
  for (const Vec3& p : sphere.positions) both.positions.push_back(p + Vec3(6, 0, 0));
  for (Face t : sphere.faces) {
    for (int& v : t) v += offset;
    both.faces.push_back(t);
  }
  const ReebGraph graph = build_reeb_graph(both, height(both, Vec3(0.2, 1, 0.1).normalized()));
  EXPECT_EQ(graph.count(CriticalKind::Minimum, 0), 1);
  EXPECT_EQ(graph.count(CriticalKind::Minimum, 1), 1);
  EXPECT_EQ(graph.count(CriticalKind::MergingSaddle, 0), 1);
  EXPECT_EQ(graph.count(CriticalKind::MergingSaddle, 1), 0);
  expect_well_formed(both, graph);
}

// Fig. 5's trade-off on a noisy sphere: seeded random radial noise at two scales, 40 bumps of
// random height (large and small protrusions) and ±5 % per-vertex jitter, with AGD as the
// function. Without the filter every jitter bump is a maximum; α = 1.01 keeps the small bumps,
// 1.1 only the larger ones, 1.5 hardly any (measured: 71, 14, 7, 1).
TEST(ReebGraph, AlphaFilterTradeOffOnANoisySphere) {
  Mesh sphere = shapes::icosphere(4);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<std::pair<Vec3, double>> bumps;
  for (int b = 0; b < 40; ++b) {
    const Vec3 direction = Vec3(uniform(random), uniform(random), uniform(random)).normalized();
    const double u = 0.5 + 0.5 * uniform(random);
    bumps.emplace_back(direction, 0.05 + 0.95 * u * u);
  }
  for (Vec3& p : sphere.positions) {
    double radius = 1.0;
    for (const auto& [direction, bump] : bumps) radius += bump * std::exp(-(p - direction).squaredNorm() / 0.0288);
    p *= radius * (1.0 + 0.05 * uniform(random));
  }
  const std::vector<double> agd = average_geodesic_distance(sphere);
  std::map<double, int> maxima;
  for (double alpha : {1.0, 1.01, 1.1, 1.5}) {
    ReebGraphOptions options;
    options.alpha = alpha;
    const ReebGraph graph = build_reeb_graph(sphere, agd, options);
    expect_equation_7(graph, 0);
    maxima[alpha] = graph.count(CriticalKind::Maximum);
  }
  EXPECT_GE(maxima[1.0], 3 * maxima[1.01]);
  EXPECT_GE(2 * maxima[1.01], 3 * maxima[1.1]);
  EXPECT_LT(maxima[1.5], maxima[1.1]);
  EXPECT_GE(maxima[1.1], 3);  // the large bumps survive the paper's α
}

// Eq. 7 on every closed shared mesh of genus > 0, with AGD (16 sources keep the suite fast; the
// equation holds for any function) and the paper's α.
TEST(ReebGraph, Equation7OnSharedMeshes) {
  if (!testing::shared_meshes_present()) GTEST_SKIP() << "no shared meshes";
  for (const testing::GenusMesh& entry : testing::shared_genus_meshes()) {
    SCOPED_TRACE(entry.file);
    const Mesh mesh = load_mesh(testing::shared_mesh_path(entry.file).string()).mesh;
    AgdOptions agd;
    agd.sources = 16;
    const ReebGraph graph = build_reeb_graph(mesh, average_geodesic_distance(mesh, agd));
    expect_equation_7(graph, entry.genus);
    expect_well_formed(mesh, graph);
  }
}

}  // namespace
}  // namespace fa
