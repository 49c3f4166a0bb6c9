#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/shapes.hpp"
#include "core/shapes_protrusions.hpp"
#include "core/shapes_revolution.hpp"
#include "core/topology.hpp"
#include "segmenters/feature_identification.hpp"

namespace fa {
namespace {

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
  for (const Mesh& mesh : {shapes::ellipsoid(1, 1, 3, 4), shapes::ellipsoid(2, 2, 0.5, 4), shapes::ellipsoid(1, 1, 1, 4),
                           shapes::capsule(1.0, 4.0, 48, 40, 12)}) {
    std::vector<FeatureRegion> regions;
    const FeatureIdentificationReport report = run(mesh, regions);
    EXPECT_EQ(report.cuts, 0);
    EXPECT_EQ(regions.size(), 1u);
    EXPECT_TRUE(report.warnings.empty());
  }
}

TEST(FeatureIdentification, SphereWithFourArmsGivesFiveRegions) {
  const shapes::ProtrusionShape shape = shapes::sphere_with_four_arms();
  std::vector<FeatureRegion> regions;
  const FeatureIdentificationReport report = run(shape.mesh, regions);
  EXPECT_EQ(report.cuts, 4);
  ASSERT_EQ(regions.size(), 5u);
  EXPECT_TRUE(report.warnings.empty());
  expect_closed_genus_zero(regions, shape.mesh.num_faces());
  // Each arm tip lies in a region of its own, cut off at that tip; the body holds no tip.
  std::vector<int> tip_regions;
  for (int tip : shape.tips) {
    for (int r = 0; r < static_cast<int>(regions.size()); ++r) {
      const std::vector<int>& sources = regions[r].surface.vertex_source;
      if (std::find(sources.begin(), sources.end(), tip) != sources.end()) tip_regions.push_back(r);
    }
  }
  ASSERT_EQ(tip_regions.size(), 4u);
  std::sort(tip_regions.begin(), tip_regions.end());
  EXPECT_EQ(std::unique(tip_regions.begin(), tip_regions.end()), tip_regions.end());
  for (int r : tip_regions) EXPECT_NE(regions[r].tip_source, -1);
  // An arm region is the arm: its input faces lie beyond the sphere (|x| or |y| > 0.9 radius).
  for (int r : tip_regions) {
    const TrackedMesh& arm = regions[r].surface;
    int outside = 0, input = 0;
    for (int f = 0; f < arm.mesh.num_faces(); ++f) {
      if (arm.is_filler(f)) continue;
      ++input;
      const Vec3 p = shape.mesh.positions[shape.mesh.faces[arm.face_source[f]][0]];
      if (std::max(std::abs(p.x()), std::abs(p.y())) > 0.9) ++outside;
    }
    EXPECT_GT(outside, 0.95 * input);
  }
}

// The number of cuts is bounded: past max_features the rest of the body stays as it is, and the
// report says so (the search never runs away on a surface with many tips).
TEST(FeatureIdentification, StopsAfterMaxFeaturesWithAWarning) {
  const shapes::ProtrusionShape shape = shapes::sphere_with_four_arms();
  FeatureIdentificationOptions options;
  options.max_features = 2;
  FeatureIdentificationReport report;
  const std::vector<FeatureRegion> regions = identify_features(TrackedMesh::from_input(shape.mesh), options, report);
  EXPECT_EQ(report.cuts, 2);
  ASSERT_EQ(regions.size(), 3u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("max_features = 2"), std::string::npos);
  expect_closed_genus_zero(regions, shape.mesh.num_faces());
}

// The AGD of every piece comes from one sampling of the surface: with the samples taken on the
// surface itself, identify_features gives the same regions as when it samples on its own.
TEST(FeatureIdentification, SamplesOfTheSurfaceGiveTheSameRegions) {
  const shapes::ProtrusionShape shape = shapes::sphere_with_four_arms();
  const TrackedMesh surface = TrackedMesh::from_input(shape.mesh);
  const FeatureIdentificationOptions options;
  const std::unique_ptr<GeodesicSolver> solver = make_geodesic_solver(shape.mesh, options.agd.backend);
  const PieceAgd samples(surface, *solver, options.agd);
  FeatureIdentificationReport with_samples, without;
  const std::vector<FeatureRegion> one = identify_features(surface, samples, options, with_samples);
  const std::vector<FeatureRegion> two = identify_features(surface, options, without);
  ASSERT_EQ(one.size(), two.size());
  for (size_t r = 0; r < one.size(); ++r) {
    EXPECT_EQ(one[r].surface.face_source, two[r].surface.face_source);
    EXPECT_EQ(one[r].agd, two[r].agd);
  }
}

}  // namespace
}  // namespace fa
