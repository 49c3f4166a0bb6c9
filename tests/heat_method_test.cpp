#include "core/heat_method.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/fast_marching.hpp"
#include "core/agd.hpp"
#include "core/shapes.hpp"
#include "core/validation.hpp"

namespace fa {
namespace {

struct RelativeError {
  double mean = 0.0, max = 0.0;
};

// Over the vertices at least `near` away from the source (exact distance).
template <class Exact>
RelativeError relative_error(const std::vector<double>& distance, int source, Exact exact, double near = 0.0) {
  RelativeError error;
  int count = 0;
  for (int v = 0; v < static_cast<int>(distance.size()); ++v) {
    if (v == source || exact(v) < near) continue;
    const double e = std::abs(distance[v] - exact(v)) / exact(v);
    error.max = std::max(error.max, e);
    error.mean += e;
    ++count;
  }
  error.mean /= count;
  return error;
}

RelativeError sphere_error(int subdivisions, double near = 0.0) {
  const Mesh mesh = shapes::icosphere(subdivisions);
  const std::vector<double> distance = HeatMethodSolver(mesh).distances(std::vector<int>{0});
  const Vec3 s = mesh.positions[0].normalized();
  return relative_error(distance, 0, [&](int v) {
    return std::acos(std::clamp(mesh.positions[v].normalized().dot(s), -1.0, 1.0));
  }, near);
}

// The heat method is smooth but biased: t = h^2 rounds the distance off near the source (about 19 %
// too large on the one-ring at every resolution), so its maximum is taken beyond 0.3 radians.
TEST(HeatMethod, IcosphereMatchesGreatCircleDistancesAndConverges) {
  const RelativeError coarse = sphere_error(3);
  const RelativeError fine = sphere_error(4);
  EXPECT_LE(fine.mean, 0.015);
  EXPECT_LT(fine.mean, coarse.mean);
  EXPECT_LE(sphere_error(4, 0.3).max, 0.05);
}

TEST(HeatMethod, PlaneWithBoundaryAveragesNeumannAndDirichlet) {
  const Mesh mesh = shapes::grid(40, 40, 1.0, 1.0);
  const int source = 20 * 41 + 20;
  const std::vector<double> distance = HeatMethodSolver(mesh).distances(std::vector<int>{source});
  const RelativeError error = relative_error(distance, source, [&](int v) {
    return (mesh.positions[v] - mesh.positions[source]).norm();
  });
  EXPECT_LE(error.mean, 0.03);
  for (const double d : distance) EXPECT_TRUE(std::isfinite(d));
}

TEST(HeatMethod, AgreesWithFastMarchingOnAShapeWithBoundaryAndComponents) {
  Mesh mesh = shapes::open_cylinder(1.0, 4.0, 48, 48);
  const int second = mesh.num_vertices();
  const Mesh other = shapes::icosphere(2);
  for (const Vec3& p : other.positions) mesh.positions.push_back(p + Vec3(10.0, 0.0, 0.0));
  for (const Face& f : other.faces) mesh.faces.push_back({f[0] + second, f[1] + second, f[2] + second});
  const std::vector<int> sources = {5};
  const std::vector<double> heat = HeatMethodSolver(mesh).distances(sources);
  const std::vector<double> marching = fast_marching_distances(mesh, sources);
  double mean = 0.0;
  for (int v = 0; v < second; ++v) {
    if (v == 5) continue;
    mean += std::abs(heat[v] - marching[v]) / marching[v] / (second - 1);
  }
  EXPECT_LE(mean, 0.03);
  for (int v = second; v < mesh.num_vertices(); ++v) EXPECT_EQ(heat[v], kUnreachable);
  EXPECT_EQ(heat[5], 0.0);
}

// The bunny has obtuse triangles and is about 100 edges across: at t = h^2 the far field of some
// sources (vertex 1322) was below double precision and came out inverted, and the farthest-point
// sampling of AGD then gave one source most of the area (heat AGD maximum 4.1 against 1.8).
TEST(HeatMethod, FarFieldOnTheBunnyAgreesWithFastMarching) {
  const Mesh mesh = load_mesh(std::string(FEATUREATLAS_DATA_DIR) + "/bunny.obj").mesh;
  const HeatMethodSolver heat(mesh);
  const FastMarchingSolver marching(mesh);
  for (const int source : {0, 1322, 2667}) {
    const int sources[] = {source};
    const std::vector<double> h = heat.distances(sources), f = marching.distances(sources);
    double error = 0.0, largest = 0.0;
    for (size_t v = 0; v < f.size(); ++v) {
      error += std::abs(h[v] - f[v]);
      largest = std::max(largest, f[v]);
    }
    EXPECT_LT(error / f.size(), 0.05 * largest) << "source " << source;
  }
  AgdOptions options;
  options.sources = 64;
  const std::vector<double> by_marching = average_geodesic_distance(mesh, marching, options);
  const std::vector<double> by_heat = average_geodesic_distance(mesh, heat, options);
  EXPECT_NEAR(*std::max_element(by_heat.begin(), by_heat.end()),
              *std::max_element(by_marching.begin(), by_marching.end()), 0.15);
}

TEST(HeatMethod, RejectsIsolatedSources) {
  Mesh mesh = shapes::grid(3, 3);
  mesh.positions.emplace_back(1.0, 1.0, 1.0);
  const HeatMethodSolver solver(mesh);
  try {
    solver.distances(std::vector<int>{mesh.num_vertices() - 1});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 16 is isolated"), std::string::npos);
  }
  EXPECT_THROW(solver.distances(std::vector<int>{99}), InputError);
}

TEST(HeatMethod, IsSelectedThroughTheBackendFactory) {
  const Mesh mesh = shapes::icosphere(2);
  EXPECT_NE(dynamic_cast<HeatMethodSolver*>(make_geodesic_solver(mesh, GeodesicBackend::Heat).get()), nullptr);
  EXPECT_NE(dynamic_cast<FastMarchingSolver*>(make_geodesic_solver(mesh, GeodesicBackend::FastMarching).get()),
            nullptr);
  EXPECT_EQ(parse_geodesic_backend("heat"), GeodesicBackend::Heat);
  EXPECT_EQ(parse_geodesic_backend("fast-marching"), GeodesicBackend::FastMarching);
  EXPECT_THROW(parse_geodesic_backend("dijkstra"), ConfigError);
}

}  // namespace
}  // namespace fa
