#include "segmenters/piece_agd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "core/fast_marching.hpp"
#include "core/shapes.hpp"
#include "core/shapes_protrusions.hpp"
#include "segmenters/feature_identification.hpp"

namespace fa {
namespace {

TEST(PieceAgd, TheSampledSurfaceHasTheAgdOfAverageGeodesicDistance) {
  const Mesh mesh = shapes::sphere_with_four_arms().mesh;
  const FastMarchingSolver solver(mesh);
  for (int n : {0, 1, 2}) {
    const AgdOptions options{.n = n, .sources = 48};
    const PieceAgd samples(TrackedMesh::from_input(mesh), solver, options);
    EXPECT_EQ(samples.num_samples(), 48);
    const std::vector<double> expected = average_geodesic_distance(mesh, solver, options);
    const std::vector<double> agd = samples.surface_agd();
    ASSERT_EQ(agd.size(), expected.size());
    for (size_t v = 0; v < agd.size(); ++v) EXPECT_NEAR(agd[v], expected[v], 1e-5 * expected[v]) << "n " << n;
    // The whole surface as a piece of itself: every vertex is sampled, nothing to interpolate.
    const std::vector<double> same = samples.piece_agd(TrackedMesh::from_input(mesh));
    for (size_t v = 0; v < agd.size(); ++v) EXPECT_NEAR(same[v], agd[v], 1e-12 * agd[v]);
  }
}

// The pieces feature identification cuts from the four-armed sphere (body and four arms, holes
// filled): the AGD restricted to each piece is close to the AGD computed on the piece itself, and
// it is largest at the same place (the arm's tip, the body's filled holes).
TEST(PieceAgd, PiecesGetTheirOwnAgdWithoutNewSolves) {
  const Mesh mesh = shapes::sphere_with_four_arms().mesh;
  const FastMarchingSolver solver(mesh);
  const AgdOptions options{.n = 2, .sources = 128};
  const PieceAgd samples(TrackedMesh::from_input(mesh), solver, options);
  FeatureIdentificationReport report;
  FeatureIdentificationOptions feature_options;
  feature_options.agd = options;
  const std::vector<FeatureRegion> regions =
      identify_features(TrackedMesh::from_input(mesh), samples, feature_options, report);
  ASSERT_EQ(regions.size(), 5u);
  for (const FeatureRegion& region : regions) {
    const std::vector<double> piece = samples.piece_agd(region.surface);
    const std::vector<double> own = average_geodesic_distance(region.surface.mesh, options);
    ASSERT_EQ(piece.size(), own.size());
    EXPECT_GE(samples.cells_on(region.surface), 16);
    double worst = 0.0;  // relative to the value
    for (size_t v = 0; v < own.size(); ++v) {
      ASSERT_TRUE(std::isfinite(piece[v])) << v;
      worst = std::max(worst, std::abs(piece[v] - own[v]) / own[v]);
    }
    EXPECT_LT(worst, 0.03) << "piece of " << region.surface.mesh.num_faces() << " faces";
    EXPECT_DOUBLE_EQ(*std::min_element(piece.begin(), piece.end()), 1.0);
    // Where the piece's own AGD is largest (an arm's tip, one of the body's filled holes, which
    // are alike by symmetry), the restricted AGD is as large as anywhere, to 1 %.
    const double top = *std::max_element(piece.begin(), piece.end());
    EXPECT_GT(piece[std::max_element(own.begin(), own.end()) - own.begin()], 0.99 * top);
  }
}

TEST(PieceAgd, VerticesWithoutAnInputVertexGetContinuedDistances) {
  // A piece whose vertex 0 was created by a filling: its distances are continued from its
  // neighbours along edges, so its AGD stays close to the true one.
  const Mesh mesh = shapes::icosphere(3);
  const FastMarchingSolver solver(mesh);
  const PieceAgd samples(TrackedMesh::from_input(mesh), solver, {.sources = 32});
  const std::vector<double> exact = samples.surface_agd();
  TrackedMesh piece = TrackedMesh::from_input(mesh);
  piece.vertex_source[0] = -1;
  const std::vector<double> agd = samples.piece_agd(piece);
  EXPECT_NEAR(agd[0], exact[0], 0.02 * exact[0]);
  EXPECT_EQ(samples.cells_on(piece), 32);
  // A piece with no sampled vertex at all has no AGD from the samples.
  piece.vertex_source.assign(piece.vertex_source.size(), -1);
  EXPECT_TRUE(samples.piece_agd(piece).empty());
  EXPECT_EQ(samples.cells_on(piece), 0);
}

TEST(PieceAgd, RejectsBadOptions) {
  const Mesh mesh = shapes::icosphere(1);
  const FastMarchingSolver solver(mesh);
  EXPECT_THROW(PieceAgd(TrackedMesh::from_input(mesh), solver, {.n = 3}), ConfigError);
  EXPECT_THROW(PieceAgd(TrackedMesh::from_input(mesh), solver, {.sources = -1}), ConfigError);
  EXPECT_THROW(PieceAgd(TrackedMesh::from_input(Mesh{}), solver, {}), InputError);
}

}  // namespace
}  // namespace fa
