// Splitting a chart in two (segmenters/chart_split.hpp): disks, every input face once, the cut
// across the chart's longest axis, and a chart too small to split left whole.

#include <gtest/gtest.h>

#include "core/chart.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "segmenters/chart_split.hpp"

namespace fa {
namespace {

void expect_pieces_of(const Chart& chart, const std::vector<Chart>& pieces) {
  std::vector<int> seen(chart.mesh.num_faces(), 0);
  for (const Chart& piece : pieces) {
    EXPECT_TRUE(is_topological_disk(piece.mesh));
    EXPECT_EQ(piece.profile, chart.profile);
    EXPECT_EQ(piece.region, chart.region);
    for (int f = 0; f < piece.mesh.num_faces(); ++f)
      if (!piece.is_filler(f)) ++seen[piece.face_source[f]];
  }
  for (int f = 0; f < chart.mesh.num_faces(); ++f) {
    if (!chart.is_filler(f)) {
      EXPECT_EQ(seen[chart.face_source[f]], 1) << "face " << f;
    }
  }
}

TEST(ChartSplit, LongStripIsCutAcrossItsLength) {
  // A 4 x 1 strip: the two halves are the parts left and right of x = 2.
  const Chart chart = make_chart(TrackedMesh::from_input(shapes::grid(16, 4, 4.0, 1.0)), "flat", 3);
  const std::vector<Chart> pieces = split_chart(chart);
  ASSERT_EQ(pieces.size(), 2u);
  expect_pieces_of(chart, pieces);
  for (const Chart& piece : pieces) {
    double low = 1e9, high = -1e9;
    for (const Vec3& p : piece.mesh.positions) low = std::min(low, p.x()), high = std::max(high, p.x());
    EXPECT_LE(high - low, 2.5) << "a piece spans x " << low << " .. " << high;
    EXPECT_NEAR(piece.mesh.num_faces(), chart.mesh.num_faces() / 2, chart.mesh.num_faces() / 8);
  }
}

TEST(ChartSplit, ChartWithFillerKeepsOnlyTheFillerItsPiecesNeed) {
  // A disk whose middle ring of faces is marked filler: a hole that each piece closes in part or
  // not at all; every input face still lands in exactly one disk.
  TrackedMesh mesh = TrackedMesh::from_input(shapes::disk(8, 24));
  for (int f = 0; f < mesh.mesh.num_faces(); ++f) {
    Vec3 centre = Vec3::Zero();
    for (int v : mesh.mesh.faces[f]) centre += mesh.mesh.positions[v] / 3.0;
    if (centre.norm() < 0.3) mesh.face_source[f] = -1;
  }
  const Chart chart = make_chart(mesh, "sphere", 0);
  const std::vector<Chart> pieces = split_chart(chart);
  ASSERT_GE(pieces.size(), 2u);
  expect_pieces_of(chart, pieces);
}

TEST(ChartSplit, ChartOfOneFaceStaysWhole) {
  Mesh triangle;
  triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.faces = {{0, 1, 2}};
  const Chart chart = make_chart(TrackedMesh::from_input(triangle), "disk", -1);
  const std::vector<Chart> pieces = split_chart(chart);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].mesh.faces, chart.mesh.faces);
}

}  // namespace
}  // namespace fa
