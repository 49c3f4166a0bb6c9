#include "core/fast_marching.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.hpp"
#include "core/farthest_point_sampling.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

struct RelativeError {
  double mean = 0.0, max = 0.0;
};

// Relative error of `distance` against the exact value at every vertex outside `excluded`.
template <class Exact>
RelativeError relative_error(const Mesh& mesh, const std::vector<double>& distance, const std::vector<char>& excluded,
                             Exact exact) {
  RelativeError error;
  int count = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (excluded[v]) continue;
    const double truth = exact(v);
    const double e = std::abs(distance[v] - truth) / truth;
    error.max = std::max(error.max, e);
    error.mean += e;
    ++count;
  }
  error.mean /= count;
  return error;
}

// The source and its one-ring, where a first-order method is not expected to be accurate.
std::vector<char> source_and_one_ring(const Mesh& mesh, int source) {
  const Topology topology = build_topology(mesh);
  std::vector<char> excluded(mesh.num_vertices(), 0);
  excluded[source] = 1;
  for (const int u : topology.vertex_neighbors.row(source)) excluded[u] = 1;
  return excluded;
}

int nearest_vertex(const Mesh& mesh, const Vec3& point) {
  int best = 0;
  for (int v = 1; v < mesh.num_vertices(); ++v)
    if ((mesh.positions[v] - point).norm() < (mesh.positions[best] - point).norm()) best = v;
  return best;
}

int count_obtuse_angles(const Mesh& mesh) {
  int obtuse = 0;
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.positions[f[k]];
      if ((mesh.positions[f[(k + 1) % 3]] - p).dot(mesh.positions[f[(k + 2) % 3]] - p) < 0.0) ++obtuse;
    }
  return obtuse;
}

void expect_euclidean_on_plane(const Mesh& mesh, int source, double tolerance) {
  const std::vector<double> distance = fast_marching_distances(mesh, std::vector<int>{source});
  const Vec3 origin = mesh.positions[source];
  const RelativeError error = relative_error(mesh, distance, source_and_one_ring(mesh, source),
                                             [&](int v) { return (mesh.positions[v] - origin).norm(); });
  EXPECT_LE(error.max, tolerance);
  EXPECT_EQ(distance[source], 0.0);
}

TEST(FastMarching, RightTriangleGridGivesEuclideanDistances) {
  const Mesh mesh = shapes::grid(40, 30, 4.0, 3.0);
  expect_euclidean_on_plane(mesh, nearest_vertex(mesh, Vec3(1.3, 1.1, 0.0)), 0.005);
  expect_euclidean_on_plane(mesh, 0, 0.005);  // a corner: the front sweeps the whole grid one way
}

TEST(FastMarching, ShearedGridWithObtuseTrianglesGivesEuclideanDistances) {
  // Shearing makes one angle of every triangle obtuse (about 130 degrees).
  Mesh mesh = shapes::grid(40, 40, 1.0, 1.0);
  for (Vec3& p : mesh.positions) p.x() += 1.2 * p.y();
  ASSERT_GE(count_obtuse_angles(mesh), mesh.num_faces() / 2);
  const FastMarchingSolver solver(mesh);
  EXPECT_LT(solver.unsplit_obtuse_corners(), mesh.num_faces() / 10);  // only near the boundary
  expect_euclidean_on_plane(mesh, nearest_vertex(mesh, Vec3(1.1, 0.5, 0.0)), 0.005);
  expect_euclidean_on_plane(mesh, 0, 0.005);
}

// Randomly perturbed and anisotropically stretched grids: many obtuse triangles of all shapes.
TEST(FastMarching, IrregularPlanarMeshesStayAboveEuclideanAndWithinTwoPercent) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);
  Mesh perturbed = shapes::grid(50, 50, 1.0, 1.0);
  for (Vec3& p : perturbed.positions) {
    const bool boundary = p.x() <= 0.0 || p.x() >= 1.0 || p.y() <= 0.0 || p.y() >= 1.0;
    if (!boundary) p += Vec3(jitter(random), jitter(random), 0.0) / 50.0;
  }
  Mesh stretched = shapes::grid(120, 12, 1.0, 1.0);
  for (Vec3& p : stretched.positions) p = Vec3(8.0 * p.x() + 0.9 * p.y(), p.y(), 0.0);
  for (const Mesh* mesh : {&perturbed, &stretched}) {
    ASSERT_GT(count_obtuse_angles(*mesh), mesh->num_faces() / 5);
    for (const int source : {0, nearest_vertex(*mesh, bounding_box(*mesh).extent() / 2.0)}) {
      const std::vector<double> distance = fast_marching_distances(*mesh, std::vector<int>{source});
      const Vec3 origin = mesh->positions[source];
      for (int v = 0; v < mesh->num_vertices(); ++v) {
        ASSERT_FALSE(std::isnan(distance[v])) << v;
        const double euclidean = (mesh->positions[v] - origin).norm();
        ASSERT_GE(distance[v], euclidean * (1.0 - 1e-12)) << "vertex " << v;
      }
      const RelativeError error = relative_error(*mesh, distance, source_and_one_ring(*mesh, source),
                                                 [&](int v) { return (mesh->positions[v] - origin).norm(); });
      EXPECT_LE(error.max, 0.02);
    }
  }
}

RelativeError sphere_error(int subdivisions) {
  const Mesh mesh = shapes::icosphere(subdivisions);
  const int source = 0;
  const std::vector<double> distance = fast_marching_distances(mesh, std::vector<int>{source});
  std::vector<char> excluded(mesh.num_vertices(), 0);
  excluded[source] = 1;
  const Vec3 s = mesh.positions[source].normalized();
  return relative_error(mesh, distance, excluded, [&](int v) {
    return std::acos(std::clamp(mesh.positions[v].normalized().dot(s), -1.0, 1.0));
  });
}

TEST(FastMarching, IcosphereMatchesGreatCircleDistancesAndConverges) {
  const RelativeError coarse = sphere_error(4);  // 5120 faces
  const RelativeError fine = sphere_error(5);    // 20480 faces
  EXPECT_LE(fine.mean, 0.01);
  EXPECT_LE(fine.max, 0.03);
  EXPECT_LT(fine.mean, coarse.mean);
  EXPECT_LT(fine.max, coarse.max);
}

// Where the fronts of two sources meet, a vertex can only take edge paths (a planar update through
// vertices reached from different sources would undershoot), so values there are upper bounds.
TEST(FastMarching, SeveralSourcesGiveTheDistanceToTheNearest) {
  const Mesh mesh = shapes::grid(30, 30, 1.0, 1.0);
  const std::vector<int> sources = {0, 500, 960};
  const FastMarchingSolver solver(mesh);
  const std::vector<double> together = solver.distances(sources);
  std::vector<char> excluded(mesh.num_vertices(), 0);
  for (const int s : sources) {
    EXPECT_EQ(together[s], 0.0);
    excluded[s] = 1;
  }
  const auto nearest = [&](int v) {
    double d = kUnreachable;
    for (const int s : sources) d = std::min(d, (mesh.positions[v] - mesh.positions[s]).norm());
    return d;
  };
  for (int v = 0; v < mesh.num_vertices(); ++v) ASSERT_GE(together[v], nearest(v) * (1.0 - 1e-12)) << v;
  const RelativeError error = relative_error(mesh, together, excluded, nearest);
  EXPECT_LE(error.mean, 0.002);
  EXPECT_LE(error.max, 0.025);
}

TEST(FastMarching, DoesNotCrossBoundariesOrLeaveTheComponent) {
  // A unit square with a slit x in [0.475, 0.525] from the bottom up to y = 0.7, plus a separate triangle
  // and an unreferenced vertex.
  const int n = 40;
  const Mesh square = shapes::grid(n, n, 1.0, 1.0);
  Mesh mesh;
  mesh.positions = square.positions;
  for (const Face& f : square.faces) {
    const Vec3 centroid = (square.positions[f[0]] + square.positions[f[1]] + square.positions[f[2]]) / 3.0;
    const bool in_slit = std::abs(centroid.x() - 0.5) < 1.0 / n && centroid.y() < 0.7;
    if (!in_slit) mesh.faces.push_back(f);
  }
  const int first_extra = mesh.num_vertices();
  mesh.positions.insert(mesh.positions.end(), {Vec3(3, 0, 0), Vec3(4, 0, 0), Vec3(3, 1, 0), Vec3(9, 9, 9)});
  mesh.faces.push_back({first_extra, first_extra + 1, first_extra + 2});
  const int isolated = first_extra + 3;

  const int left = nearest_vertex(mesh, Vec3(0.3, 0.0, 0.0));
  const int right = nearest_vertex(mesh, Vec3(0.7, 0.0, 0.0));
  const std::vector<double> distance = fast_marching_distances(mesh, std::vector<int>{left});
  // The shortest path goes around the top of the slit: (0.3,0) -> (0.475,0.7) -> (0.525,0.7) -> (0.7,0).
  const double around = 2.0 * Vec2(0.175, 0.7).norm() + 0.05;
  EXPECT_GE(distance[right], around);
  EXPECT_LE(distance[right], around * 1.02);
  for (int v = first_extra; v <= isolated; ++v) EXPECT_EQ(distance[v], kUnreachable);
}

TEST(FastMarching, RejectsIsolatedAndOutOfRangeSources) {
  Mesh mesh = shapes::grid(2, 2);
  mesh.positions.emplace_back(5.0, 5.0, 5.0);
  const int isolated = mesh.num_vertices() - 1;
  const FastMarchingSolver solver(mesh);
  try {
    solver.distances(std::vector<int>{isolated});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex " + std::to_string(isolated) + " is isolated"), std::string::npos);
  }
  EXPECT_THROW(solver.distances(std::vector<int>{-1}), InputError);
  EXPECT_THROW(solver.distances(std::vector<int>{isolated + 1}), InputError);
  EXPECT_THROW(solver.distances(std::vector<int>{}), InputError);
}

TEST(FarthestPointSampling, TakesTheFarthestVertexEachTime) {
  const Mesh mesh = shapes::icosphere(3);
  const FastMarchingSolver solver(mesh);
  const FarthestPointSamples result = farthest_point_samples(solver, 12, 5);
  ASSERT_EQ(result.samples.size(), 12u);
  EXPECT_EQ(result.samples[0], 5);
  for (size_t i = 1; i < result.samples.size(); ++i) {
    // The stopped fronts must agree with full marches from all samples taken before.
    const std::vector<int> previous(result.samples.begin(), result.samples.begin() + i);
    const std::vector<double> full = solver.distances(previous);
    const double farthest = *std::max_element(full.begin(), full.end());
    EXPECT_GE(full[result.samples[i]], farthest * (1.0 - 1e-3)) << "sample " << i;
  }
  const std::vector<double> full = solver.distances(result.samples);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_NEAR(result.distance[v], full[v], 0.02 * full[v]) << v;  // full: upper bound where fronts meet
    EXPECT_EQ(result.samples[result.nearest_sample[v]] == v, result.distance[v] == 0.0);
  }
  // On a sphere 12 farthest points spread almost like an icosahedron (1.1 radians apart).
  for (size_t i = 0; i < result.samples.size(); ++i) {
    const std::vector<double> from = solver.distances(std::vector<int>{result.samples[i]});
    for (size_t j = 0; j < i; ++j) EXPECT_GT(from[result.samples[j]], 0.8);
  }
  // More samples than vertices: every vertex once.
  const Mesh small = shapes::grid(2, 2);
  const std::vector<int> all = farthest_point_sampling(FastMarchingSolver(small), 100, 0);
  EXPECT_EQ(all.size(), 9u);
  EXPECT_THROW(farthest_point_sampling(solver, 0, 0), ConfigError);
}

}  // namespace
}  // namespace fa
