#include <gtest/gtest.h>

#include <cmath>

#include "core/shapes.hpp"
#include "core/shapes_revolution.hpp"
#include "core/topology.hpp"
#include "segmenters/feature_identification.hpp"

namespace fa {
namespace {

Mesh scaled_sphere(double sx, double sy, double sz, int subdivisions = 4) {
  Mesh mesh = shapes::icosphere(subdivisions);
  for (Vec3& p : mesh.positions) p = Vec3(sx * p.x(), sy * p.y(), sz * p.z());
  return mesh;
}

// A unit sphere pushed out into `arms` long arms along the given directions.
Mesh sphere_with_arms(const std::vector<Vec3>& directions, double length) {
  Mesh mesh = shapes::icosphere(5);
  for (Vec3& p : mesh.positions) {
    double lift = 0.0;
    for (const Vec3& d : directions) {
      const double angle = std::acos(std::clamp(p.normalized().dot(d.normalized()), -1.0, 1.0));
      const double t = std::clamp((0.32 - angle) / (0.32 - 0.2), 0.0, 1.0);  // 1 on the arm, 0 off it
      lift = std::max(lift, t * t * (3 - 2 * t));
    }
    p *= 1.0 + length * lift;
  }
  return mesh;
}

FeatureIdentificationReport run(const Mesh& mesh, std::vector<FeatureRegion>& regions) {
  FeatureIdentificationReport report;
  regions = identify_features(TrackedMesh::from_input(mesh), {}, report);
  return report;
}

void expect_closed_genus_zero(const std::vector<FeatureRegion>& regions, int input_faces) {
  std::vector<int> seen(input_faces, 0);
  for (const FeatureRegion& region : regions) {
    const std::vector<ComponentInfo> info = component_info(region.surface.mesh);
    ASSERT_EQ(info.size(), 1u);
    EXPECT_TRUE(info[0].closed());
    EXPECT_EQ(info[0].genus, 0);
    for (int f : region.surface.face_source)
      if (f >= 0) ++seen[f];
  }
  for (int count : seen) EXPECT_EQ(count, 1);
}

TEST(FeatureIdentification, SmoothConvexShapesHaveNoFeature) {
  for (const Mesh& mesh : {scaled_sphere(1, 1, 3), scaled_sphere(2, 2, 0.5), scaled_sphere(1, 1, 1),
                           shapes::capsule(1.0, 4.0, 48, 40, 12)}) {
    std::vector<FeatureRegion> regions;
    const FeatureIdentificationReport report = run(mesh, regions);
    EXPECT_EQ(report.cuts, 0);
    EXPECT_EQ(regions.size(), 1u);
    EXPECT_TRUE(report.warnings.empty());
  }
}

TEST(FeatureIdentification, SphereWithFourArmsGivesFiveRegions) {
  const std::vector<Vec3> directions{Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const Mesh mesh = sphere_with_arms(directions, 2.0);
  std::vector<FeatureRegion> regions;
  const FeatureIdentificationReport report = run(mesh, regions);
  EXPECT_EQ(report.cuts, 4);
  ASSERT_EQ(regions.size(), 5u);
  expect_closed_genus_zero(regions, mesh.num_faces());
  // Every arm region holds one arm tip; the body holds none.
  int arm_regions = 0;
  for (const FeatureRegion& region : regions) {
    int tips = 0;
    for (int v = 0; v < region.surface.mesh.num_vertices(); ++v) {
      const int source = region.surface.vertex_source[v];
      if (source < 0) continue;
      for (const Vec3& d : directions)
        if (mesh.positions[source].normalized().dot(d) > 0.999 && mesh.positions[source].norm() > 2.5) ++tips;
    }
    if (tips > 0) ++arm_regions;
  }
  EXPECT_EQ(arm_regions, 4);
}

}  // namespace
}  // namespace fa
