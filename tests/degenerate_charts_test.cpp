// Inputs that used to give charts with collapsed (or undefined) maps: a zero-length edge whose two
// zero-area faces were dropped (hand_zero_area.obj), and a hole filler lying back over an ear of
// the hole's boundary (kitten_cracked.off). Each defect is reproduced on a small generated mesh,
// and checked on the real file when the shared meshes are present.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "core/tracked_submesh.hpp"
#include "core/validation.hpp"
#include "metrics/atlas_stats.hpp"
#include "solvers/unfold/parameterizer.hpp"
#include "solvers/pack/packer.hpp"
#include "segmenters/chart_filler.hpp"
#include "segmenters/feature_segmenter.hpp"
#include "solvers/unfold/disk_topology.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/pack/grid_packer.hpp"
#include "tests/packing_fixtures.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

namespace fs = std::filesystem;

// An unfinished edge collapse: vertex v of a closed mesh split into v and a copy at the same
// position, its fan shared between the two, and the slit closed by two zero-area triangles on the
// zero-length edge between them (as in hand_zero_area.obj).
PolygonSoup with_zero_length_edge(const Mesh& mesh, int v) {
  const Topology topology = build_topology(mesh);
  const std::vector<int> ring = ordered_one_ring(mesh, topology, v, "generated");
  const int n = static_cast<int>(ring.size());
  const int half = n / 2;
  PolygonSoup soup;
  soup.path = "generated.obj";
  soup.format = "obj";
  soup.positions = mesh.positions;
  const int copy = mesh.num_vertices();
  soup.positions.push_back(mesh.positions[v]);
  for (const Face& t : mesh.faces) {
    const int k = t[0] == v ? 0 : (t[1] == v ? 1 : (t[2] == v ? 2 : -1));
    std::vector<int> polygon(t.begin(), t.end());
    if (k >= 0) {
      // Faces (v, ring[i], ring[i+1]) with i >= half move to the copy.
      const int next = t[(k + 1) % 3];
      const int i = static_cast<int>(std::find(ring.begin(), ring.end(), next) - ring.begin());
      if (i >= half) polygon[k] = copy;
    }
    soup.polygons.push_back(polygon);
  }
  soup.polygons.push_back({v, ring[half], copy});
  soup.polygons.push_back({v, copy, ring[0]});
  for (int p = 0; p < static_cast<int>(soup.polygons.size()); ++p) soup.polygon_record.push_back(p);
  return soup;
}

TEST(DegenerateCharts, ZeroLengthEdgeIsCollapsedNotLeftAsASlit) {
  const Mesh sphere = shapes::icosphere(2);
  const ValidatedMesh loaded = validate_and_repair(with_zero_length_edge(sphere, 7));
  const RepairReport& report = loaded.report;
  EXPECT_EQ(report.collapsed_edges, 1);
  EXPECT_EQ(report.zero_area_faces, (std::vector<int>{sphere.num_faces(), sphere.num_faces() + 1}));
  EXPECT_EQ(report.unreferenced_vertices, 0);
  EXPECT_TRUE(report.repaired());
  ASSERT_FALSE(report.warnings.empty());
  // The surface is the sphere again: closed, genus 0, every original vertex and face.
  const std::vector<ComponentInfo> info = component_info(loaded.mesh);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].boundary_loops, 0);
  EXPECT_EQ(info[0].genus, 0);
  EXPECT_EQ(loaded.mesh.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(loaded.mesh.num_faces(), sphere.num_faces());
  for (const Vec3& p : loaded.mesh.positions) EXPECT_NEAR(p.norm(), 1.0, 1e-12);
  EXPECT_THROW(validate_and_repair(with_zero_length_edge(sphere, 7), {.strict = true}), InputError);
}

TEST(DegenerateCharts, ZeroLengthEdgeIsNotCollapsedWhereThatPinchesTheSurface) {
  // A strip of four triangles whose middle edge 1-4 has zero length: both of its ends are on the
  // boundary and the edge is interior, so welding them would join the two outer triangles at one
  // vertex only (a bow tie). The zero-area faces are dropped instead.
  PolygonSoup soup;
  soup.path = "strip.obj";
  soup.format = "obj";
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 0, 0}, {2, 1, 0}};
  soup.polygons = {{0, 1, 4}, {0, 4, 3}, {1, 2, 4}, {2, 5, 4}};
  soup.polygon_record = {0, 1, 2, 3};
  const ValidatedMesh loaded = validate_and_repair(soup);
  EXPECT_EQ(loaded.report.collapsed_edges, 0);
  EXPECT_EQ(loaded.report.zero_area_faces, (std::vector<int>{0, 2}));
  EXPECT_EQ(loaded.mesh.num_faces(), 2);
}

// A fan around one interior vertex b whose faces after the first lie back over it in 3D, like the
// filler of a hole around an ear of its boundary: the 3D angles at b add up to twice the first
// face's angle, so the shape-preserving weights would put b on the edge a-c.
TEST(DegenerateCharts, FloaterKeepsEveryTriangleOpenAtAFold) {
  Mesh fan;
  const double theta = std::numbers::pi / 3.0;
  fan.positions.push_back({0, 0, 0});  // b
  fan.positions.push_back({1, 0, 0});  // a
  fan.positions.push_back({std::cos(theta), std::sin(theta), 0});  // c
  const int folded = 4;
  for (int j = 1; j < folded; ++j) {
    const double phi = theta * (1.0 - static_cast<double>(j) / folded);
    fan.positions.push_back({0.8 * std::cos(phi), 0.8 * std::sin(phi), 0.0});
  }
  const int ring = fan.num_vertices() - 1;
  for (int k = 0; k < ring; ++k) fan.faces.push_back({0, 1 + k, 1 + (k + 1) % ring});
  const std::vector<Vec2> uv = floater_parameterization(fan, "fold");
  const EmbeddingCheck check = check_embedding(TrackedMesh::from_input(fan), uv);
  EXPECT_TRUE(check.ok()) << check.describe();
  double total = 0.0;
  for (const Face& t : fan.faces) total += signed_uv_area(uv, t);
  for (const Face& t : fan.faces) EXPECT_GT(signed_uv_area(uv, t), 0.01 * total / fan.num_faces());
}

// Floater's map of every chart the feature segmenter cuts from `file`: defined, an embedding,
// and no input triangle squeezed below 1e-6 of its share of the chart's area.
void expect_open_floater_maps(const std::string& file) {
  const std::optional<Submesh> part = fixtures::first_component_of_shared_mesh(file);
  if (!part) GTEST_SKIP() << "no shared meshes at " << FEATUREATLAS_SHARED_MESHES_DIR;
  Progress quiet;
  const Segmentation segmentation = FeatureSegmenter(FeatureSegmenterOptions{}).segment(part->mesh, quiet);
  ASSERT_GT(segmentation.charts.size(), 1u);
  for (size_t c = 0; c < segmentation.charts.size(); ++c) {
    SCOPED_TRACE("chart " + std::to_string(c));
    const Chart& chart = segmentation.charts[c];
    std::vector<Vec2> uv;
    ASSERT_NO_THROW(uv = floater_parameterization(chart.mesh, "chart " + std::to_string(c)));
    const EmbeddingCheck check = check_embedding(chart, uv);
    EXPECT_TRUE(check.ok()) << check.describe();
    double uv_area = 0.0, surface = 0.0;
    for (int f = 0; f < chart.mesh.num_faces(); ++f)
      if (!chart.is_filler(f)) {
        uv_area += signed_uv_area(uv, chart.mesh.faces[f]);
        surface += face_area(chart.mesh, f);
      }
    int squeezed = 0;
    for (int f = 0; f < chart.mesh.num_faces(); ++f)
      if (!chart.is_filler(f) && signed_uv_area(uv, chart.mesh.faces[f]) / uv_area < 1e-6 * face_area(chart.mesh, f) / surface)
        ++squeezed;
    EXPECT_EQ(squeezed, 0);
  }
}

TEST(DegenerateCharts, HandZeroAreaIsClosedAndEveryChartHasAFloaterMap) {
  const fs::path path = fs::path(FEATUREATLAS_SHARED_MESHES_DIR) / "hand_zero_area.obj";
  if (!fs::exists(path)) GTEST_SKIP() << "no shared meshes at " << FEATUREATLAS_SHARED_MESHES_DIR;
  const ValidatedMesh loaded = load_mesh(path.string());
  EXPECT_EQ(loaded.report.collapsed_edges, 1);
  EXPECT_EQ(loaded.report.zero_area_faces.size(), 2u);
  const std::vector<ComponentInfo> info = component_info(loaded.mesh);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].boundary_loops, 0);
  EXPECT_EQ(info[0].genus, 1);
  expect_open_floater_maps("hand_zero_area.obj");
}

TEST(DegenerateCharts, KittenCrackedChartsHaveOpenFloaterMaps) { expect_open_floater_maps("kitten_cracked.off"); }


// A unit square as two triangles whose UV map squeezes the first one to `height` in v: at the
// chart's scale its area ratio is about 4 × height.
ChartUV squeezed_square(double height) {
  Mesh square;
  square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.faces = {{0, 1, 2}, {0, 2, 3}};
  ChartUV chart;
  static_cast<TrackedMesh&>(chart.chart) = TrackedMesh::from_input(square);
  chart.uv = {{0, 0}, {1, 0}, {0.5, height}, {0, 1}};
  return chart;
}

TEST(DegenerateCharts, EmbeddingCheckRejectsNearlyCollapsedTriangles) {
  const ChartUV collapsed = squeezed_square(1e-13);
  const EmbeddingCheck check = check_embedding(collapsed.chart, collapsed.uv);
  EXPECT_EQ(check.flipped_triangles + check.degenerate_triangles, 0);
  EXPECT_EQ(check.negligible_triangles, 1);
  EXPECT_FALSE(check.ok());
  EXPECT_NE(check.describe().find("1 nearly collapsed"), std::string::npos) << check.describe();
  // The ratio is the chart's own: scaling or moving the map changes nothing.
  ChartUV moved = collapsed;
  for (Vec2& p : moved.uv) p = 1e-3 * p + Vec2(0.5, -0.25);
  EXPECT_EQ(check_embedding(moved.chart, moved.uv).negligible_triangles, 1);
  const ChartUV thin = squeezed_square(1e-8);
  EXPECT_TRUE(check_embedding(thin.chart, thin.uv).ok());
  EXPECT_FALSE(check_embedding(thin.chart, thin.uv, {.min_area_ratio = 1e-6}).ok());
}

TEST(DegenerateCharts, PackingKeepsEveryAcceptedTriangleOpen) {
  // A chart just above the embedding check's threshold, far from the origin, among others: after
  // the packer's rotation, scaling and translation (every turn, and with mirroring off) its thin
  // triangle keeps its orientation and its share of the area.
  for (const double angle : {0.0, 0.3, 1.2, 2.5}) {
    std::vector<ChartUV> charts = fixtures::assorted_charts(6);
    ChartUV thin = squeezed_square(5e-10);
    const Eigen::Rotation2Dd rotation(angle);
    for (Vec2& p : thin.uv) p = 1e4 * (rotation * p) + Vec2(3e7, -1e7);
    ASSERT_TRUE(check_embedding(thin.chart, thin.uv).ok());
    const double before = signed_uv_area(thin.uv, thin.chart.mesh.faces[0]) /
                          (signed_uv_area(thin.uv, thin.chart.mesh.faces[0]) + signed_uv_area(thin.uv, thin.chart.mesh.faces[1]));
    charts.push_back(thin);
    // The fixtures' own windings (some of their maps are mirrored), to compare with afterwards.
    std::vector<std::vector<double>> winding(charts.size());
    for (size_t c = 0; c < charts.size(); ++c)
      for (const Face& t : charts[c].chart.mesh.faces) winding[c].push_back(signed_uv_area(charts[c].uv, t));
    Progress quiet;
    pack_charts_on_grid(charts, GridPackerOptions{}, quiet);
    for (size_t c = 0; c < charts.size(); ++c)
      for (size_t f = 0; f < winding[c].size(); ++f)
        EXPECT_GT(winding[c][f] * signed_uv_area(charts[c].uv, charts[c].chart.mesh.faces[f]), 0.0) << c << " " << f;
    const ChartUV& packed = charts.back();
    const EmbeddingCheck check = check_embedding(packed.chart, packed.uv);
    EXPECT_TRUE(check.ok()) << check.describe();
    const double after = signed_uv_area(packed.uv, packed.chart.mesh.faces[0]) /
                         (signed_uv_area(packed.uv, packed.chart.mesh.faces[0]) +
                          signed_uv_area(packed.uv, packed.chart.mesh.faces[1]));
    EXPECT_NEAR(after / before, 1.0, 1e-3) << angle;
  }
}

// A 12 × 12 grid that is filler except an annulus of input faces around a filled hole ([1,5]² minus
// [2,4]²) and a block of input faces ([7,11]²), joined only through filler: as a chart, Floater's
// map would spread both over the whole grid.
TEST(DegenerateCharts, FillerIsTrimmedToTheHolesOfEachInputPiece) {
  Chart chart;
  static_cast<TrackedMesh&>(chart) = TrackedMesh::from_input(shapes::grid(12, 12, 12.0, 12.0));
  chart.region = 3;
  auto inside = [](const Vec3& p, double lo, double hi) { return p.x() > lo && p.x() < hi && p.y() > lo && p.y() < hi; };
  int annulus = 0, hole = 0, block = 0;
  for (int f = 0; f < chart.mesh.num_faces(); ++f) {
    const Face& t = chart.mesh.faces[f];
    const Vec3 centre = (chart.mesh.positions[t[0]] + chart.mesh.positions[t[1]] + chart.mesh.positions[t[2]]) / 3.0;
    if (inside(centre, 2, 4)) {
      chart.face_source[f] = -1;
      ++hole;
    } else if (inside(centre, 1, 5)) {
      ++annulus;
    } else if (inside(centre, 7, 11)) {
      ++block;
    } else {
      chart.face_source[f] = -1;
    }
  }
  ASSERT_EQ(hole, 8);
  FillerTrimReport report;
  const std::vector<Chart> charts = trim_chart_filler(chart, &report);
  ASSERT_EQ(charts.size(), 2u);
  EXPECT_EQ(report.charts_split, 1);
  EXPECT_EQ(report.filler_faces_removed, 288 - annulus - block - hole);
  int inputs = 0;
  for (const Chart& piece : charts) {
    EXPECT_EQ(piece.region, 3);
    EXPECT_EQ(euler_characteristic(piece.mesh), 1);
    EXPECT_EQ(boundary_loops(piece.mesh, build_topology(piece.mesh)).size(), 1u);
    inputs += piece.num_input_faces();
    // The filler kept is the annulus's hole and nothing else.
    for (int f = 0; f < piece.mesh.num_faces(); ++f) {
      if (!piece.is_filler(f)) continue;
      const Face& t = piece.mesh.faces[f];
      const Vec3 centre = (piece.mesh.positions[t[0]] + piece.mesh.positions[t[1]] + piece.mesh.positions[t[2]]) / 3.0;
      EXPECT_TRUE(inside(centre, 2, 4)) << "filler face " << f;
    }
  }
  EXPECT_EQ(inputs, annulus + block);
  EXPECT_EQ(charts[0].mesh.num_faces() - charts[0].num_input_faces(), hole);
  EXPECT_EQ(charts[1].mesh.num_faces(), charts[1].num_input_faces());
  // A chart without filler comes back as it is; one without input faces goes.
  const std::vector<Chart> same = trim_chart_filler(charts[1]);
  ASSERT_EQ(same.size(), 1u);
  EXPECT_EQ(same[0].mesh.faces, charts[1].mesh.faces);
  Chart filler_only = chart;
  std::fill(filler_only.face_source.begin(), filler_only.face_source.end(), -1);
  EXPECT_TRUE(trim_chart_filler(filler_only).empty());
}

// The faces of a 3 x 3 grid (unit cells) whose centroids satisfy `keep`, as a chart tracking the grid.
template <typename Keep>
Chart grid_chart(Keep keep) {
  const TrackedMesh grid = TrackedMesh::from_input(shapes::grid(3, 3, 3.0, 3.0));
  std::vector<int> faces;
  for (int f = 0; f < grid.mesh.num_faces(); ++f) {
    const Face& t = grid.mesh.faces[f];
    if (keep((grid.mesh.positions[t[0]] + grid.mesh.positions[t[1]] + grid.mesh.positions[t[2]]) / 3.0)) faces.push_back(f);
  }
  Chart chart;
  static_cast<TrackedMesh&>(chart) = extract_tracked_submesh(grid, faces);
  return chart;
}

// A piece of one or two input triangles (what filler trimming splits off) goes back into the
// neighbour it shares input edges with, when the union is a disk; not when the union would close
// a ring around a hole.
TEST(DegenerateCharts, SmallChartsJoinTheirNeighbourWhenTheUnionIsADisk) {
  auto in_cell = [](const Vec3& c, int i, int j) { return c.x() > i && c.x() < i + 1 && c.y() > j && c.y() < j + 1; };
  // The corner cell's lower triangle (centroid below the diagonal) against the rest of the grid.
  auto corner_triangle = [&](const Vec3& c) { return in_cell(c, 2, 0) && c.y() - 0.0 < 1.0 - (c.x() - 2.0); };
  Chart host = grid_chart([&](const Vec3& c) { return !corner_triangle(c); });
  host.region = 4;
  host.profile = "flat";
  Chart piece = grid_chart(corner_triangle);
  ASSERT_EQ(piece.mesh.num_faces(), 1);
  ASSERT_EQ(host.mesh.num_faces(), 17);
  std::vector<Chart> charts{piece, host};
  FillerTrimReport report;
  merge_small_charts(charts, 3, &report);
  ASSERT_EQ(charts.size(), 1u);
  EXPECT_EQ(report.charts_merged, 1);
  EXPECT_EQ(charts[0].region, 4);
  EXPECT_EQ(charts[0].profile, "flat");
  EXPECT_EQ(charts[0].num_input_faces(), 18);
  EXPECT_TRUE(is_topological_disk(charts[0].mesh));
  // Glued, not laid beside: every grid vertex once.
  EXPECT_EQ(charts[0].mesh.num_vertices(), 16);
  std::vector<int> sources = charts[0].vertex_source;
  std::sort(sources.begin(), sources.end());
  EXPECT_EQ(std::adjacent_find(sources.begin(), sources.end()), sources.end());
  // Below the threshold nothing moves.
  std::vector<Chart> kept{piece, host};
  merge_small_charts(kept, 1);
  EXPECT_EQ(kept.size(), 2u);

  // A C around the centre cell, and the cell that would close it into a ring: no merge.
  auto gap = [&](const Vec3& c) { return in_cell(c, 2, 1); };
  const Chart c_shape = grid_chart([&](const Vec3& c) { return !in_cell(c, 1, 1) && !gap(c); });
  ASSERT_TRUE(is_topological_disk(c_shape.mesh));
  std::vector<Chart> ring{c_shape, grid_chart(gap)};
  ASSERT_EQ(ring[1].mesh.num_faces(), 2);
  merge_small_charts(ring, 3);
  ASSERT_EQ(ring.size(), 2u);
  EXPECT_EQ(ring[0].mesh.faces, c_shape.mesh.faces);
}

// bunny_nonmanifold.ply: the loader's cuts of its non-manifold edges and of its Moebius part leave
// slits, which segmentation fills. Where the optimum closes such a slit, the free filler vertices
// inside it were trapped between its sides: the scaffold triangles around them collapsed, bounded
// every projected-Newton step (to 6e-8 of the way) and left the largest component's atlas at GL
// mean 10^3. With such vertices dropped from the scaffold the holes are triangulated from their
// boundaries, and the atlas reaches the stretch of a clean bunny's.
TEST(DegenerateCharts, FilledSlitsOfBunnyNonmanifoldDoNotStallTheUnfolding) {
  const std::optional<Submesh> part = fixtures::first_component_of_shared_mesh("bunny_nonmanifold.ply");
  if (!part) GTEST_SKIP() << "no shared meshes at " << FEATUREATLAS_SHARED_MESHES_DIR;
  Progress quiet;
  const Segmentation segmentation = FeatureSegmenter(FeatureSegmenterOptions{}).segment(part->mesh, quiet);
  register_solvers();
  const auto parameterizer = ParameterizerRegistry::instance().create(
      YAML::Load("{name: scaffold, metric: green-lagrange, optimizer: {name: projected-newton}}"), "parameterizer");
  std::vector<ChartUV> charts;
  for (size_t c = 0; c < segmentation.charts.size(); ++c) {
    charts.push_back(parameterizer->parameterize(segmentation.charts[c], "chart " + std::to_string(c), 1, quiet));
    EXPECT_TRUE(charts.back().warnings.empty()) << charts.back().warnings.front();
  }
  const AtlasStretchStats stats = measure_stretch(charts);
  EXPECT_EQ(stats.flipped, 0);
  EXPECT_EQ(stats.degenerate, 0);
  EXPECT_LT(stats.gl_mean_e, 2.0);
}

TEST(DegenerateCharts, InvertedTrianglesChartsHaveOpenFloaterMaps) { expect_open_floater_maps("inverted_triangles.obj"); }

}  // namespace
}  // namespace fa
