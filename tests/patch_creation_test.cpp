#include <gtest/gtest.h>

#include <cmath>

#include "core/agd.hpp"
#include "core/close_boundaries.hpp"
#include "core/covariance.hpp"
#include "core/shapes.hpp"
#include "core/shapes_revolution.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "segmenters/patch_creation.hpp"

namespace fa {
namespace {

std::vector<Chart> patches(const Mesh& mesh, PatchCreationReport& report, const PatchCreationOptions& options = {}) {
  FeatureRegion region;
  region.surface = TrackedMesh::from_input(mesh);
  region.agd = average_geodesic_distance(mesh);
  std::vector<Chart> charts = create_patches(region, 7, options, report);
  // Every chart is a disk; every face of the region is in exactly one chart.
  std::vector<int> seen(mesh.num_faces(), 0);
  for (const Chart& chart : charts) {
    EXPECT_TRUE(is_topological_disk(chart.mesh));
    EXPECT_EQ(chart.region, 7);
    for (int f : chart.face_source) ++seen[f];
  }
  for (int count : seen) EXPECT_EQ(count, 1);
  return charts;
}

TEST(PatchCreation, ElongatedEllipsoidIsOneLinearPatch) {
  PatchCreationReport report;
  const std::vector<Chart> charts = patches(shapes::ellipsoid(1, 1, 3, 4), report);
  ASSERT_EQ(charts.size(), 1u);
  EXPECT_EQ(charts[0].profile, "linear");
  EXPECT_EQ(report.linear, 1);
  EXPECT_EQ(report.repairs, 0);
  // The cut runs from pole to pole: its copies of vertices lie on the boundary of the one disk.
  const Topology topology = build_topology(charts[0].mesh);
  const std::vector<std::vector<int>> loops = boundary_loops(charts[0].mesh, topology);
  ASSERT_EQ(loops.size(), 1u);
  double top = -INFINITY, bottom = INFINITY;
  for (int v : loops[0]) top = std::max(top, charts[0].mesh.positions[v].z()), bottom = std::min(bottom, charts[0].mesh.positions[v].z());
  EXPECT_GT(top, 2.9);
  EXPECT_LT(bottom, -2.9);
}

TEST(PatchCreation, CapsuleIsLinear) {
  PatchCreationReport report;
  const std::vector<Chart> charts = patches(shapes::capsule(1.0, 4.0, 48, 40, 12), report);
  ASSERT_EQ(charts.size(), 1u);
  EXPECT_EQ(charts[0].profile, "linear");
}

TEST(PatchCreation, FlattenedEllipsoidIsTwoFlatPatches) {
  PatchCreationReport report;
  const std::vector<Chart> charts = patches(shapes::ellipsoid(2, 2, 0.5, 4), report);
  ASSERT_EQ(charts.size(), 2u);
  EXPECT_EQ(report.flat, 1);
  EXPECT_EQ(report.repairs, 0);
  EXPECT_EQ(report.filled_sides_joined, 0);
  // One patch is the top (z > 0) and one the bottom, split along the rim.
  for (const Chart& chart : charts) {
    EXPECT_EQ(chart.profile, "flat");
    double sum = 0.0;
    for (const Vec3& p : chart.mesh.positions) sum += p.z();
    EXPECT_GT(std::abs(sum / chart.mesh.num_vertices()), 0.2);
  }
  const double a0 = surface_area(charts[0].mesh), a1 = surface_area(charts[1].mesh);
  EXPECT_NEAR(a0 / a1, 1.0, 0.1);
}

// The faces of `mesh` whose centroid lies above z = `height`, closed over their rim by filler faces,
// as a feature region.
FeatureRegion filled_top(const Mesh& mesh, double height) {
  const TrackedMesh whole = TrackedMesh::from_input(mesh);
  std::vector<int> top;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    double z = 0.0;
    for (int v : mesh.faces[f]) z += mesh.positions[v].z() / 3.0;
    if (z > height) top.push_back(f);
  }
  FeatureRegion region;
  region.surface = extract_tracked_submesh(whole, top);
  EXPECT_EQ(close_boundaries(region.surface).size(), 1u);
  region.agd = average_geodesic_distance(region.surface.mesh);
  return region;
}

TEST(PatchCreation, DomeClosedOverItsRimIsOneChartOfItsInputFaces) {
  // An open hemisphere closed by a flat filler disk is a flat ellipsoid whose lower side is the
  // filler (π against 2π of input area): the Voronoi split would make a ring around the filler.
  const FeatureRegion region = filled_top(shapes::uv_sphere(32, 48), 0.0);
  PatchCreationReport report;
  const std::vector<Chart> charts = create_patches(region, 3, {}, report);
  EXPECT_EQ(report.flat, 1);
  EXPECT_EQ(report.filled_sides_joined, 1);
  ASSERT_EQ(charts.size(), 1u);
  EXPECT_TRUE(is_topological_disk(charts[0].mesh));
  EXPECT_EQ(charts[0].num_input_faces(), region.surface.num_input_faces());
  EXPECT_EQ(charts[0].mesh.num_faces(), charts[0].num_input_faces());  // no filler left

  PatchCreationOptions halves;
  halves.join_filled_sides = false;
  PatchCreationReport halves_report;
  EXPECT_EQ(create_patches(region, 3, halves, halves_report).size(), 2u);
  EXPECT_EQ(halves_report.filled_sides_joined, 0);
}

TEST(PatchCreation, FlatShapeWithASmallFilledHoleKeepsBothHalves) {
  // A flattened ellipsoid with a small cap cut off at one rim point: the filler is a sliver of
  // one half, so the halves stay (and the filler stays in its half, closing it).
  Mesh lying = shapes::ellipsoid(2, 2, 0.5, 4);
  for (Vec3& p : lying.positions) p = Vec3(p.z(), p.y(), p.x());  // the rim's far point up
  const FeatureRegion region = filled_top(lying, -1.85);
  PatchCreationReport report;
  const std::vector<Chart> charts = create_patches(region, 3, {}, report);
  EXPECT_EQ(report.flat, 1);
  EXPECT_EQ(report.filled_sides_joined, 0);
  ASSERT_EQ(charts.size(), 2u);
  int input = 0, filler = 0;
  for (const Chart& chart : charts) {
    EXPECT_TRUE(is_topological_disk(chart.mesh));
    input += chart.num_input_faces();
    filler += chart.mesh.num_faces() - chart.num_input_faces();
  }
  EXPECT_EQ(input, region.surface.num_input_faces());
  EXPECT_EQ(filler, region.surface.mesh.num_faces() - region.surface.num_input_faces());
}

TEST(PatchCreation, SphereIsTwoBaseballPatchesOfNearlyEqualArea) {
  PatchCreationReport report;
  const std::vector<Chart> charts = patches(shapes::ellipsoid(1.0, 1.02, 0.98, 4), report);
  ASSERT_EQ(charts.size(), 2u);
  EXPECT_EQ(report.sphere, 1);
  EXPECT_EQ(report.repairs, 0);
  for (const Chart& chart : charts) EXPECT_EQ(chart.profile, "sphere");
  const double a0 = surface_area(charts[0].mesh), a1 = surface_area(charts[1].mesh);
  EXPECT_NEAR(a0 / a1, 1.0, 0.1);
  // A baseball half is no hemisphere: it reaches over all six axis directions' neighbourhoods.
  for (const Chart& chart : charts) {
    double zmin = INFINITY, zmax = -INFINITY;
    for (const Vec3& p : chart.mesh.positions) zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
    EXPECT_GT(zmax - zmin, 1.5);
  }
}

TEST(PatchCreation, SphereWithoutBaseballGivesHemispheres) {
  PatchCreationOptions options;
  options.baseball = false;
  PatchCreationReport report;
  EXPECT_EQ(patches(shapes::ellipsoid(1.0, 1.02, 0.98, 4), report, options).size(), 2u);
  EXPECT_EQ(report.flat, 1);
}

TEST(PatchCreation, CurvedCylinderFallsBackToLinear) {
  // A capsule bent along a circle of radius 1.3 over about 300 degrees: its covariance is that of
  // a flat shape, but its centre lies outside it.
  Mesh bent = shapes::capsule(0.4, 6.0, 32, 60, 8);
  for (Vec3& p : bent.positions) {
    const double angle = p.z() / 1.3;
    const double r = 1.3 + p.x();
    p = Vec3(r * std::cos(angle), p.y(), r * std::sin(angle));
  }
  EXPECT_NE(classify_profile(surface_covariance(bent).eigenvalues).profile, ShapeProfile::Linear);
  PatchCreationReport report;
  const std::vector<Chart> charts = patches(bent, report);
  ASSERT_EQ(charts.size(), 1u);
  EXPECT_EQ(charts[0].profile, "linear");
  EXPECT_EQ(report.curved_cylinders, 1);
}

TEST(PatchCreation, RayExitAndWindingNumber) {
  const Mesh sphere = shapes::icosphere(3);
  EXPECT_NEAR(winding_number(sphere, Vec3(0.1, 0.2, 0.0)), 1.0, 1e-9);
  EXPECT_NEAR(winding_number(sphere, Vec3(3.0, 0.0, 0.0)), 0.0, 1e-9);
  const int top = farthest_ray_exit(sphere, Vec3::Zero(), Vec3(0, 0, 1));
  ASSERT_GE(top, 0);
  EXPECT_GT(sphere.positions[top].z(), 0.95);
  EXPECT_EQ(farthest_ray_exit(sphere, Vec3(5, 0, 0), Vec3(1, 0, 0)), -1);
}

TEST(PatchCreation, SplitIntoDisksMakesDisksOfAnything) {
  // A torus is no disk; split_into_disks gives disks holding every face once.
  const TrackedMesh torus = TrackedMesh::from_input(shapes::torus(2.0, 0.5, 24, 12));
  const std::vector<TrackedMesh> disks = split_into_disks(torus);
  EXPECT_GE(disks.size(), 2u);
  int faces = 0;
  for (const TrackedMesh& disk : disks) {
    EXPECT_TRUE(is_topological_disk(disk.mesh));
    faces += disk.mesh.num_faces();
  }
  EXPECT_EQ(faces, torus.mesh.num_faces());
}

}  // namespace
}  // namespace fa
