// Seam length (metrics/seam_length.hpp): edges where the texture is discontinuous, and only those.

#include <gtest/gtest.h>

#include <cmath>

#include "core/shapes.hpp"
#include "metrics/seam_length.hpp"

namespace fa {
namespace {

TEST(SeamLength, SharedCornersAreNoSeamAndSplitCornersAre) {
  // Two triangles of a unit square sharing the diagonal 0-2 (length sqrt 2).
  Mesh square;
  square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.faces = {{0, 1, 2}, {0, 2, 3}};
  const SeamStats joined = measure_seams(square, {{0, 1, 2}, {0, 2, 3}});
  EXPECT_EQ(joined.edges, 0);  // the outer edges are the mesh's boundary, never seams
  EXPECT_DOUBLE_EQ(joined.length, 0.0);

  // One end of the diagonal has its own texture corner in the second face.
  const SeamStats cut = measure_seams(square, {{0, 1, 2}, {0, 4, 3}});
  EXPECT_EQ(cut.edges, 1);
  EXPECT_NEAR(cut.length, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(cut.relative_length, std::sqrt(2.0) / 1.0, 1e-12);  // area 1
}

TEST(SeamLength, FaceCornersOfTheirOwnMakeEveryEdgeASeamAndTheScaleDropsOut) {
  std::vector<double> relative;
  for (double scale : {1.0, 10.0}) {
    Mesh cube = shapes::cube(2);  // [-1,1]^3, closed: every edge has two faces
    for (Vec3& p : cube.positions) p *= scale;
    std::vector<Face> corners;
    for (int f = 0; f < cube.num_faces(); ++f) corners.push_back({3 * f, 3 * f + 1, 3 * f + 2});
    const SeamStats seams = measure_seams(cube, corners);
    EXPECT_EQ(seams.edges, cube.num_faces() * 3 / 2);
    // Per side (a 2x2 grid of unit cells, times the scale): 4 inner cell edges, 4 diagonals, and
    // 8 border edges that the neighbouring side shares.
    const double per_side = scale * (4 + 4 * std::sqrt(2.0) + 8 / 2.0);
    EXPECT_NEAR(seams.length, 6 * per_side, 1e-9 * scale);
    EXPECT_NEAR(seams.relative_length, seams.length / std::sqrt(24.0 * scale * scale), 1e-9);
    relative.push_back(seams.relative_length);
  }
  EXPECT_NEAR(relative[0], relative[1], 1e-9);
}

}  // namespace
}  // namespace fa
