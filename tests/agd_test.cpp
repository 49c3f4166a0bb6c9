#include "core/agd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include <tbb/global_control.h>

#include "core/errors.hpp"
#include "core/fast_marching.hpp"
#include "core/shapes.hpp"
#include "core/shapes_protrusions.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"

namespace fa {
namespace {

double minimum(const std::vector<double>& values) { return *std::min_element(values.begin(), values.end()); }
double maximum(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

Mesh scaled(Mesh mesh, double factor) {
  for (Vec3& p : mesh.positions) p *= factor;
  return mesh;
}

// Two meshes side by side as one (the second's indices shifted).
Mesh concatenated(const Mesh& a, const Mesh& b, const Vec3& offset) {
  Mesh mesh = a;
  for (const Vec3& p : b.positions) mesh.positions.push_back(p + offset);
  for (const Face& f : b.faces) mesh.faces.push_back({f[0] + a.num_vertices(), f[1] + a.num_vertices(), f[2] + a.num_vertices()});
  return mesh;
}

TEST(ShapesProtrusions, SphereWithFourArmsIsAClosedOrientedGenusZeroSurface) {
  const shapes::ProtrusionShape shape = shapes::sphere_with_four_arms();
  const std::vector<ComponentInfo> info = component_info(shape.mesh);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_TRUE(info[0].closed());
  EXPECT_EQ(info[0].genus, 0);
  EXPECT_EQ(info[0].vertices, shape.mesh.num_vertices());
  // Consistent orientation: every directed edge appears once.
  std::set<std::pair<int, int>> directed;
  for (const Face& f : shape.mesh.faces)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(directed.insert({f[k], f[(k + 1) % 3]}).second);
  double volume = 0.0;
  for (const Face& t : shape.mesh.faces)
    volume += shape.mesh.positions[t[0]].dot(shape.mesh.positions[t[1]].cross(shape.mesh.positions[t[2]])) / 6.0;
  EXPECT_GT(volume, 4.0);  // more than the unit ball, less than the ball plus four arms of radius 0.3
  EXPECT_LT(volume, 4.2 + 4 * 3.3 * 3.1416 * 0.3 * 0.3);
  ASSERT_EQ(shape.tips.size(), 4u);
  for (const int tip : shape.tips) EXPECT_NEAR(shape.mesh.positions[tip].norm(), 1.0 + 3.0 + 0.24, 0.05);
  EXPECT_THROW(shapes::sphere_with_four_arms({.face_subdivisions = 7}), ConfigError);
}

TEST(Agd, MinimumIsOneAndScalingChangesNothing) {
  // Randomly displaced, so that farthest-point sampling meets no ties that rounding could break
  // differently at another scale.
  Mesh mesh = shapes::sphere_with_four_arms({.face_subdivisions = 8, .arm_width = 2}).mesh;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (Vec3& p : mesh.positions) p += Vec3(jitter(random), jitter(random), jitter(random));
  for (const int sources : {32, 0}) {
    const std::vector<double> agd = average_geodesic_distance(mesh, {.sources = sources});
    EXPECT_EQ(minimum(agd), 1.0);
    const std::vector<double> big = average_geodesic_distance(scaled(mesh, 37.3), {.sources = sources});
    for (int v = 0; v < mesh.num_vertices(); ++v) ASSERT_NEAR(agd[v], big[v], 1e-9 * agd[v]) << v;
  }
}

TEST(Agd, IsNearlyConstantOnASphere) {
  const Mesh mesh = shapes::icosphere(4);
  for (const int n : {1, 2}) {
    const std::vector<double> agd = average_geodesic_distance(mesh, {.n = n});
    EXPECT_EQ(minimum(agd), 1.0);
    EXPECT_LT(maximum(agd), 1.01) << "n = " << n;
  }
  // AGD_inf from K sources misses the farthest point by up to the sampling radius, so it needs
  // every vertex to be flat on a sphere.
  const std::vector<double> agd = average_geodesic_distance(shapes::icosphere(3), {.n = 0, .sources = 0});
  EXPECT_LT(maximum(agd), 1.02);
}

TEST(Agd, AboveThresholdMaximaAreExactlyTheFourArmTips) {
  const shapes::ProtrusionShape shape = shapes::sphere_with_four_arms();
  const std::set<int> tips(shape.tips.begin(), shape.tips.end());
  for (const GeodesicBackend backend : {GeodesicBackend::FastMarching, GeodesicBackend::Heat})
    for (const int n : {1, 2, 0}) {
      const std::vector<double> agd = average_geodesic_distance(shape.mesh, {.n = n, .backend = backend});
      const std::vector<int> maxima = agd_local_maxima(shape.mesh, agd, kAgdFeatureThreshold);
      EXPECT_EQ(std::set<int>(maxima.begin(), maxima.end()), tips)
          << geodesic_backend_name(backend) << ", n = " << n;
      // Local maxima without threshold include the tips, sorted by decreasing AGD.
      const std::vector<int> all = agd_local_maxima(shape.mesh, agd, -std::numeric_limits<double>::infinity());
      EXPECT_GE(all.size(), 4u);
      for (size_t i = 1; i < all.size(); ++i) EXPECT_GE(agd[all[i - 1]], agd[all[i]]);
    }
}

TEST(Agd, AllVerticesAsSourcesIsTheExactVertexAreaQuadrature) {
  const Mesh mesh = shapes::torus(2.0, 0.7, 24, 10);
  const std::vector<double> areas = vertex_areas(mesh);
  const FastMarchingSolver solver(mesh);
  for (const int n : {1, 2, 0}) {
    std::vector<double> expected(mesh.num_vertices(), 0.0);
    for (int s = 0; s < mesh.num_vertices(); ++s) {
      const std::vector<double> d = solver.distances(std::vector<int>{s});
      for (int v = 0; v < mesh.num_vertices(); ++v)
        expected[v] = n == 0 ? std::max(expected[v], d[v]) : expected[v] + areas[s] * std::pow(d[v], n);
    }
    for (double& e : expected) e = n == 0 ? e : std::pow(e / surface_area(mesh), 1.0 / n);
    const double lowest = minimum(expected);
    const std::vector<double> agd = average_geodesic_distance(mesh, solver, {.n = n, .sources = 0});
    for (int v = 0; v < mesh.num_vertices(); ++v) ASSERT_NEAR(agd[v], expected[v] / lowest, 1e-12) << v;
  }
}

TEST(Agd, SameResultWithOneAndTwoThreads) {
  const Mesh mesh = shapes::sphere_with_four_arms().mesh;
  for (const GeodesicBackend backend : {GeodesicBackend::FastMarching, GeodesicBackend::Heat}) {
    std::vector<double> one, two;
    {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = average_geodesic_distance(mesh, {.backend = backend});
    }
    {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      two = average_geodesic_distance(mesh, {.backend = backend});
    }
    EXPECT_EQ(one, two) << geodesic_backend_name(backend);
  }
}

TEST(Agd, EachComponentIsNormalizedOnItsOwn) {
  const Mesh arms = shapes::sphere_with_four_arms().mesh;
  const Mesh ball = scaled(shapes::icosphere(3), 0.5);
  Mesh mesh = concatenated(arms, ball, Vec3(20.0, 0.0, 0.0));
  mesh.positions.emplace_back(50.0, 0.0, 0.0);  // an isolated vertex
  const std::vector<double> together = average_geodesic_distance(mesh);
  const std::vector<double> alone_arms = average_geodesic_distance(arms);
  const std::vector<double> alone_ball = average_geodesic_distance(concatenated(Mesh{}, ball, Vec3(20.0, 0.0, 0.0)));
  for (int v = 0; v < arms.num_vertices(); ++v) ASSERT_NEAR(together[v], alone_arms[v], 1e-12) << v;
  for (int v = 0; v < ball.num_vertices(); ++v)
    ASSERT_NEAR(together[arms.num_vertices() + v], alone_ball[v], 1e-12) << v;
  EXPECT_TRUE(std::isnan(together.back()));
  const std::vector<int> maxima = agd_local_maxima(mesh, together, kAgdFeatureThreshold);
  EXPECT_EQ(maxima.size(), 4u);  // the ball has no feature
}

TEST(Agd, OpenSurfacesKeepDistancesOnTheSurface) {
  // A long open cylinder: AGD is lowest around the middle and highest at both rims.
  const Mesh mesh = shapes::open_cylinder(0.5, 6.0, 32, 96);
  const std::vector<double> agd = average_geodesic_distance(mesh);
  int lowest = 0, highest = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (agd[v] < agd[lowest]) lowest = v;
    if (agd[v] > agd[highest]) highest = v;
  }
  EXPECT_NEAR(mesh.positions[lowest].z(), 3.0, 0.2);
  EXPECT_TRUE(mesh.positions[highest].z() < 1e-9 || mesh.positions[highest].z() > 6.0 - 1e-9);
  // Through the surface (not across the open ends) a rim point is 3 away from the middle on
  // average in z; AGD_2 at the rim over AGD_2 in the middle is about sqrt(12 + r^2...) > 1.7.
  EXPECT_GT(maximum(agd), 1.7);
}

// The default source count is the one where AGD from K sources is within 1 % of AGD's range
// of the all-vertex AGD (the table in bench/README.md; cow.off is one of its two meshes).
TEST(Agd, DefaultSourceCountConvergesOnASharedMesh) {
  const std::string path = std::string(FEATUREATLAS_SHARED_MESHES_DIR) + "/cow.off";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared meshes not found";
  const Mesh mesh = load_mesh(path).mesh;
  const FastMarchingSolver solver(mesh);
  const std::vector<double> exact = average_geodesic_distance(mesh, solver, {.sources = 0});
  const double range = maximum(exact) - minimum(exact);
  const auto max_error = [&](int sources) {
    const std::vector<double> agd = average_geodesic_distance(mesh, solver, {.sources = sources});
    double error = 0.0;
    for (int v = 0; v < mesh.num_vertices(); ++v) error = std::max(error, std::abs(agd[v] - exact[v]) / range);
    return error;
  };
  const double coarse = max_error(16), fine = max_error(AgdOptions{}.sources);
  EXPECT_LE(fine, 0.01);
  EXPECT_GT(coarse, 2.0 * fine);
}

TEST(Agd, RejectsBadOptionsAndInput) {
  const Mesh mesh = shapes::icosphere(1);
  EXPECT_THROW(average_geodesic_distance(mesh, {.n = 3}), ConfigError);
  EXPECT_THROW(average_geodesic_distance(mesh, {.sources = -1}), ConfigError);
  EXPECT_THROW(average_geodesic_distance(Mesh{}), InputError);
  EXPECT_THROW(agd_local_maxima(mesh, std::vector<double>(3, 1.0), 1.4), InputError);
}

}  // namespace
}  // namespace fa
