#include "segmenters/piece_agd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/close_boundaries.hpp"
#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/fast_marching.hpp"
#include "core/shapes.hpp"
#include "core/shapes_protrusions.hpp"
#include "core/tracked_submesh.hpp"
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
    // The whole surface as a piece of itself: every vertex is sampled, nothing to interpolate.
    const std::vector<double> agd = samples.piece_agd(TrackedMesh::from_input(mesh));
    ASSERT_EQ(agd.size(), expected.size());
    for (size_t v = 0; v < agd.size(); ++v) EXPECT_NEAR(agd[v], expected[v], 1e-5 * expected[v]) << "n " << n;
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
    // At the input vertices within 3 %; the filler vertices (interpolated) within the range of
    // the input vertices' values.
    double worst = 0.0, lo = INFINITY, hi = -INFINITY;
    for (size_t v = 0; v < own.size(); ++v) {
      ASSERT_TRUE(std::isfinite(piece[v])) << v;
      if (region.surface.vertex_source[v] < 0) continue;
      worst = std::max(worst, std::abs(piece[v] - own[v]) / own[v]);
      lo = std::min(lo, piece[v]), hi = std::max(hi, piece[v]);
    }
    EXPECT_LT(worst, 0.03) << "piece of " << region.surface.mesh.num_faces() << " faces";
    // Filler vertices get harmonic values: within the range of the input vertices'.
    for (size_t v = 0; v < own.size(); ++v) {
      if (region.surface.vertex_source[v] >= 0) continue;
      EXPECT_GE(piece[v], lo - 1e-12);
      EXPECT_LE(piece[v], hi + 1e-12);
    }
    // The tips: the arm's tip, and on the body none (its largest values are on the rims of its
    // filled holes, alike by symmetry).
    const int top = static_cast<int>(std::max_element(piece.begin(), piece.end()) - piece.begin());
    if (region.tip_source >= 0) {
      EXPECT_EQ(region.surface.vertex_source[top], region.tip_source);
    } else {
      EXPECT_GT(piece[std::max_element(own.begin(), own.end()) - own.begin()], 0.97 * piece[top]);
    }
  }
}

TEST(PieceAgd, VerticesWithoutAnInputVertexAreInterpolated) {
  // A piece whose vertex 0 was created by a filling: its value lies within its neighbours'.
  const Mesh mesh = shapes::icosphere(3);
  const FastMarchingSolver solver(mesh);
  const PieceAgd samples(TrackedMesh::from_input(mesh), solver, {.sources = 32});
  TrackedMesh piece = TrackedMesh::from_input(mesh);
  piece.vertex_source[0] = -1;
  const std::vector<double> agd = samples.piece_agd(piece);
  const Topology topology = build_topology(mesh);
  double lo = INFINITY, hi = -INFINITY, sum = 0.0;
  for (int w : topology.vertex_neighbors.row(0)) lo = std::min(lo, agd[w]), hi = std::max(hi, agd[w]), sum += agd[w];
  EXPECT_GE(agd[0], lo);
  EXPECT_LE(agd[0], hi);
  EXPECT_NEAR(agd[0], sum / topology.vertex_neighbors.row_size(0), 1e-12);
  EXPECT_EQ(samples.cells_on(piece), 32);
  // A piece with no sampled vertex at all has no AGD from the samples.
  piece.vertex_source.assign(piece.vertex_source.size(), -1);
  EXPECT_TRUE(samples.piece_agd(piece).empty());
  EXPECT_EQ(samples.cells_on(piece), 0);
}

TEST(PieceAgd, TheTwoSidesOfACutKeepTheirOwnDistances) {
  // A torus cut open along a meridian and closed: the two copies of each meridian vertex are at
  // the two ends of a bent tube, far apart along the surface. A renumbered copy of it (faces in
  // reverse order) gets the sampled surface's AGD at every input corner (to 0.5 %: its filler
  // vertices are interpolated, and their area counts for the cell of their nearest input vertex;
  // taking the wrong copy of a meridian vertex is off by half the tube's length).
  const int around = 48, tube = 16;
  std::vector<int> meridian;
  for (int j = 0; j < tube; ++j) meridian.push_back(j);
  TrackedMesh surface = cut_along_cycle(TrackedMesh::from_input(shapes::torus(2.0, 0.5, around, tube)), meridian).mesh;
  close_boundaries(surface);
  const FastMarchingSolver solver(surface.mesh);
  const PieceAgd samples(surface, solver, {.sources = 32});
  const std::vector<double> exact = samples.piece_agd(surface);
  std::vector<int> order(surface.mesh.num_faces());
  for (int f = 0; f < surface.mesh.num_faces(); ++f) order[f] = surface.mesh.num_faces() - 1 - f;
  const TrackedMesh piece = extract_tracked_submesh(surface, order);
  const std::vector<double> agd = samples.piece_agd(piece);
  for (int f = 0; f < piece.mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = piece.mesh.faces[f][k];
      if (piece.vertex_source[v] < 0) continue;
      const int original = surface.mesh.faces[order[f]][k];
      ASSERT_NEAR(agd[v], exact[original], 5e-3 * exact[original]) << "input vertex " << piece.vertex_source[v];
    }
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
