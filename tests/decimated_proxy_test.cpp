// The decimated proxy (core/decimated_proxy.hpp), distances through it (core/proxy_geodesics.hpp)
// and the feature segmenter with its AGD on a proxy: the segmentation contract (every input face in
// exactly one chart, every chart a disk with its filler), the same charts as without the proxy on a
// shape with clear features, and the same bytes for one and two threads.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <tbb/global_control.h>

#include "core/decimated_proxy.hpp"
#include "core/errors.hpp"
#include "core/fast_marching.hpp"
#include "core/manifold_check.hpp"
#include "core/proxy_geodesics.hpp"
#include "core/shapes.hpp"
#include "core/shapes_protrusions.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "segmenters/feature_segmenter.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

TEST(DecimatedProxy, KeepsTheTopologyAndCarriesEveryVertex) {
  const Mesh sphere = shapes::icosphere(5);  // 20480 faces
  const DecimatedProxy proxy = decimate_proxy(sphere, 2000);
  EXPECT_LE(proxy.mesh.num_faces(), 2000);
  EXPECT_GE(proxy.mesh.num_faces(), 1990);  // a closed mesh loses two faces per collapse
  EXPECT_EQ(euler_characteristic(proxy.mesh), 2);
  EXPECT_TRUE(find_manifold_defects(proxy.mesh, build_topology(proxy.mesh)).closed_oriented_manifold());
  ASSERT_EQ(proxy.carriers.size(), sphere.positions.size());
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const ProxyCarrier& carrier = proxy.carriers[v];
    double sum = 0.0;
    Vec3 point = Vec3::Zero();
    for (int j = 0; j < 3; ++j) {
      ASSERT_GE(carrier.corner[j], 0);
      EXPECT_GE(carrier.weight[j], 0.0f);
      sum += carrier.weight[j];
      point += carrier.weight[j] * proxy.mesh.positions[carrier.corner[j]];
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    // A 2000-face icosphere's edges are about 0.08 long: the carried point is on the proxy near
    // the vertex.
    EXPECT_LT((point - sphere.positions[v]).norm(), 0.05) << "vertex " << v;
  }
}

TEST(DecimatedProxy, IsDeterministicAndLeavesSmallMeshesAlone) {
  const Mesh mesh = shapes::sphere_with_four_arms().mesh;
  const DecimatedProxy a = decimate_proxy(mesh, 1500);
  const DecimatedProxy b = decimate_proxy(mesh, 1500);
  EXPECT_EQ(a.mesh.faces, b.mesh.faces);
  ASSERT_EQ(a.carriers.size(), b.carriers.size());
  for (size_t v = 0; v < a.carriers.size(); ++v) {
    EXPECT_EQ(a.carriers[v].corner, b.carriers[v].corner);
    EXPECT_EQ(a.carriers[v].weight, b.carriers[v].weight);
  }
  const DecimatedProxy same = decimate_proxy(mesh, mesh.num_faces());
  EXPECT_EQ(same.mesh.faces, mesh.faces);
  EXPECT_EQ(same.carriers[7].nearest(), 7);
}

TEST(DecimatedProxy, RefusesWhatItCannotDecimate) {
  Mesh fan = shapes::grid(20, 20);
  fan.faces.push_back(fan.faces[0]);  // a duplicate face: the edges it shares have three faces
  EXPECT_THROW(decimate_proxy(fan, 100), InputError);
  EXPECT_THROW(decimate_proxy(shapes::icosphere(3), 3), InputError);
  // The solver factory falls back to the mesh itself instead.
  EXPECT_EQ(make_distance_field_solver(fan, GeodesicBackend::FastMarching, {.min_faces = 10, .faces = 1000})->num_vertices(),
            fan.num_vertices());
  EXPECT_THROW(check_proxy_geodesics_options({.min_faces = -1}), ConfigError);
  EXPECT_THROW(check_proxy_geodesics_options({.faces = 10}), ConfigError);
}

TEST(ProxyGeodesics, DistancesOnASphereAreGreatCircles) {
  const Mesh sphere = shapes::icosphere(5);
  const ProxyGeodesicSolver solver(sphere, {.min_faces = 1, .faces = 5000}, GeodesicBackend::FastMarching);
  const int source[] = {0};
  const std::vector<double> distance = solver.distances(source);
  ASSERT_EQ(static_cast<int>(distance.size()), sphere.num_vertices());
  EXPECT_EQ(distance[0], 0.0);
  double worst = 0.0, sum = 0.0;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const double cosine = std::clamp(sphere.positions[v].normalized().dot(sphere.positions[0].normalized()), -1.0, 1.0);
    const double error = std::abs(distance[v] - std::acos(cosine));
    worst = std::max(worst, error);
    sum += error;
  }
  // Off by less than one proxy edge anywhere (the source moves to a proxy vertex) and by under
  // 1 % of the half circumference on average.
  const Mesh& coarse = solver.proxy().mesh;
  double edges = 0.0;
  for (const Face& face : coarse.faces)
    for (int k = 0; k < 3; ++k) edges += (coarse.positions[face[k]] - coarse.positions[face[(k + 1) % 3]]).norm();
  EXPECT_LT(worst, edges / (3.0 * coarse.num_faces()));
  EXPECT_LT(sum / sphere.num_vertices() / std::numbers::pi, 0.01);
}

// Each input face in exactly one chart, every chart a disk; returns the chart count.
int check_segmentation(const Mesh& mesh, const Segmentation& segmentation) {
  std::vector<int> seen(mesh.num_faces(), 0);
  for (const Chart& chart : segmentation.charts) {
    EXPECT_TRUE(is_topological_disk(chart.mesh));
    for (int f = 0; f < chart.mesh.num_faces(); ++f)
      if (!chart.is_filler(f)) ++seen[chart.face_source[f]];
  }
  for (int f = 0; f < mesh.num_faces(); ++f) EXPECT_EQ(seen[f], 1) << "face " << f;
  return static_cast<int>(segmentation.charts.size());
}

FeatureSegmenterOptions with_proxy(int faces) {
  FeatureSegmenterOptions options;
  options.agd.proxy = {.min_faces = 1, .faces = faces};
  options.features.agd = options.agd;
  return options;
}

TEST(ProxySegmentation, FourArmsGiveTheSameChartsThroughAProxy) {
  const Mesh mesh = shapes::sphere_with_four_arms({.face_subdivisions = 32, .arm_width = 8}).mesh;
  FeatureSegmenterOptions without;
  without.agd.proxy.min_faces = 0;
  without.features.agd = without.agd;
  const Segmentation plain = segment_by_features(mesh, without);
  const Segmentation proxied = segment_by_features(mesh, with_proxy(mesh.num_faces() / 8));
  EXPECT_EQ(check_segmentation(mesh, proxied), check_segmentation(mesh, plain));
  EXPECT_EQ(proxied.diagnostics["regions"], plain.diagnostics["regions"]);
}

TEST(ProxySegmentation, TheSameChartsForOneAndTwoThreads) {
  const Mesh mesh = shapes::torus(2.0, 0.6, 120, 48);  // genus 1: AGD twice, both on proxies
  std::vector<Segmentation> runs;
  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    runs.push_back(segment_by_features(mesh, with_proxy(2000)));
  }
  check_segmentation(mesh, runs[0]);
  ASSERT_EQ(runs[0].charts.size(), runs[1].charts.size());
  for (size_t c = 0; c < runs[0].charts.size(); ++c) {
    EXPECT_EQ(runs[0].charts[c].face_source, runs[1].charts[c].face_source);
    EXPECT_EQ(runs[0].charts[c].mesh.positions, runs[1].charts[c].mesh.positions);
  }
}

// The 100k-face shared meshes, their AGD from a proxy (the default takes one only from 200k faces).
TEST(ProxySegmentation, SharedLargeMeshesKeepTheContract) {
  const fs::path directory(FEATUREATLAS_SHARED_MESHES_DIR);
  if (!fs::is_directory(directory)) GTEST_SKIP() << "no shared meshes at " << directory;
  for (const char* name : {"kitten_106k.obj", "armadillo_86k.obj"}) {
    const fs::path path = directory / name;
    if (!fs::exists(path)) continue;
    SCOPED_TRACE(name);
    const ValidatedMesh input = load_mesh(path.string());
    FeatureSegmenterOptions options;
    options.agd.proxy.min_faces = 60000;
    ASSERT_GE(input.mesh.num_faces(), options.agd.proxy.min_faces);
    const Segmentation segmentation = segment_by_features(input.mesh, options);
    EXPECT_GE(check_segmentation(input.mesh, segmentation), 2);
  }
}

}  // namespace
}  // namespace fa
