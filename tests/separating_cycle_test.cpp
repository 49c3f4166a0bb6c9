#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "segmenters/separating_cycle.hpp"

namespace fa {
namespace {

// Faces of a uv sphere whose vertices all lie in the latitude band z in [lo, hi].
std::vector<int> band_faces(const Mesh& mesh, double lo, double hi) {
  std::vector<int> faces;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    bool inside = true;
    for (int v : mesh.faces[f]) inside = inside && mesh.positions[v].z() >= lo && mesh.positions[v].z() <= hi;
    if (inside) faces.push_back(f);
  }
  return faces;
}

std::vector<double> agd_from_height(const Mesh& mesh) {
  std::vector<double> agd;
  for (const Vec3& p : mesh.positions) agd.push_back(2.0 + p.z());
  return agd;
}

int north_pole(const Mesh& mesh) {
  int best = 0;
  for (int v = 1; v < mesh.num_vertices(); ++v)
    if (mesh.positions[v].z() > mesh.positions[best].z()) best = v;
  return best;
}

TEST(Skeleton, AnAnnulusCollapsesToOneLoopAroundIt) {
  const Mesh sphere = shapes::uv_sphere(24, 32);
  const Topology topology = build_topology(sphere);
  const std::vector<int> band = band_faces(sphere, -0.3, 0.3);
  const std::vector<double> agd = agd_from_height(sphere);
  const std::vector<int> skeleton = collapse_to_skeleton(topology, band, agd);
  const std::vector<std::vector<int>> loops = skeleton_loops(topology, skeleton);
  ASSERT_EQ(loops.size(), 1u);
  // A loop around the sphere in a uv band goes once around: one vertex per slice at least.
  EXPECT_GE(loops[0].size(), 32u);
  // Every vertex of the skeleton has degree 2 in it (a simple cycle).
  std::vector<int> degree(sphere.num_vertices(), 0);
  for (int e : skeleton)
    for (int v : topology.edges[e]) ++degree[v];
  for (int d : degree) EXPECT_TRUE(d == 0 || d == 2);
  // Collapses go through the largest AGD first, so the loop ends at the low-AGD side of the band.
  for (int v : loops[0]) EXPECT_LT(sphere.positions[v].z(), 0.0);
}

TEST(Skeleton, ADiskCollapsesToNothingAndTwoBandsToTwoLoops) {
  const Mesh sphere = shapes::uv_sphere(24, 32);
  const Topology topology = build_topology(sphere);
  const std::vector<double> agd = agd_from_height(sphere);
  EXPECT_TRUE(collapse_to_skeleton(topology, band_faces(sphere, 0.5, 1.0), agd).empty());
  std::vector<int> two = band_faces(sphere, 0.4, 0.7);
  const std::vector<int> lower = band_faces(sphere, -0.7, -0.4);
  two.insert(two.end(), lower.begin(), lower.end());
  EXPECT_EQ(skeleton_loops(topology, collapse_to_skeleton(topology, two, agd)).size(), 2u);
  // The whole closed sphere has no free edge: it is opened, then collapses to nothing.
  std::vector<int> all(sphere.num_faces());
  for (int f = 0; f < sphere.num_faces(); ++f) all[f] = f;
  EXPECT_TRUE(collapse_to_skeleton(topology, all, agd).empty());
}

TEST(SeparatingCycle, DropsUnreachableAndInnerLoops) {
  const Mesh sphere = shapes::uv_sphere(30, 40);
  const Topology topology = build_topology(sphere);
  const std::vector<double> agd = agd_from_height(sphere);
  // Three loops: a band near the equator (the separating one), one in the south (unreachable from
  // the north pole) and a small ring around a point at 50 degrees north (inside the feature).
  std::vector<int> region = band_faces(sphere, -0.15, 0.15);
  const std::vector<int> south = band_faces(sphere, -0.8, -0.6);
  region.insert(region.end(), south.begin(), south.end());
  const Vec3 centre = Vec3(std::cos(0.87), 0.0, std::sin(0.87));
  for (int f = 0; f < sphere.num_faces(); ++f) {
    bool ring = true;
    for (int v : sphere.faces[f]) {
      const double d = (sphere.positions[v] - centre).norm();
      ring = ring && d > 0.1 && d < 0.4;
    }
    if (ring) region.push_back(f);
  }
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  const std::vector<int> skeleton = collapse_to_skeleton(topology, region, agd);
  EXPECT_EQ(skeleton_loops(topology, skeleton).size(), 3u);

  int inner = -1;
  const std::vector<int> rho = choose_separating_cycle(sphere, topology, north_pole(sphere), skeleton, agd, &inner);
  ASSERT_FALSE(rho.empty());
  EXPECT_EQ(inner, 1);
  for (int v : rho) EXPECT_NEAR(sphere.positions[v].z(), 0.0, 0.16);
  // Consecutive loop vertices are joined by skeleton edges, and the loop closes.
  for (size_t i = 0; i < rho.size(); ++i) {
    const int e = topology.find_edge(rho[i], rho[(i + 1) % rho.size()]);
    ASSERT_GE(e, 0);
    EXPECT_TRUE(std::binary_search(skeleton.begin(), skeleton.end(), e));
  }
}

TEST(SeparatingCycle, NoneWhenTheSkeletonDoesNotSeparate) {
  const Mesh sphere = shapes::uv_sphere(16, 20);
  const Topology topology = build_topology(sphere);
  const std::vector<double> agd = agd_from_height(sphere);
  EXPECT_TRUE(choose_separating_cycle(sphere, topology, north_pole(sphere), {}, agd).empty());
}

}  // namespace
}  // namespace fa
