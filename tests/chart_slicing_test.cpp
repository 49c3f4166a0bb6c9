// Slicing long charts before packing (solvers/pack/chart_slicing.hpp): a strip is cut into disks
// of about square outline that together hold each of its faces exactly once with its own uv;
// square, small and holed charts stay whole; in the pipeline an unrolled torus packs far denser;
// a chart that holds the surface alone gives an end strip that completes its square.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "featureatlas/featureatlas.hpp"
#include "packing_fixtures.hpp"
#include "solvers/pack/chart_frame.hpp"
#include "solvers/pack/chart_slicing.hpp"
#include "solvers/pack/grid_packer.hpp"

namespace fa {
namespace {

// The long side over the short one of the chart's minimum-area bounding rectangle.
double outline_aspect(const ChartUV& chart) {
  const PreparedChart prepared = prepare_chart(chart, 0, ChartScale::Uniform, ChartRotation::Free, 1, 1.0);
  const Vec2 extent = prepared.frames.front().extent;
  return extent.maxCoeff() / extent.minCoeff();
}

// Each face of `chart` is in exactly one piece, with its own uv and 3D corners, and each piece is a disk.
void expect_pieces_keep_every_face(const ChartUV& chart, const std::vector<ChartUV>& pieces) {
  std::map<int, std::array<Vec2, 3>> corners;  // input face → its three corners' uv in the chart
  for (int f = 0; f < chart.chart.mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) corners[chart.chart.face_source[f]][k] = chart.uv[chart.chart.mesh.faces[f][k]];
  std::map<int, int> seen;
  for (const ChartUV& piece : pieces) {
    EXPECT_TRUE(is_topological_disk(piece.chart.mesh));
    ASSERT_EQ(piece.uv.size(), static_cast<size_t>(piece.chart.mesh.num_vertices()));
    for (int f = 0; f < piece.chart.mesh.num_faces(); ++f) {
      const int source = piece.chart.face_source[f];
      ++seen[source];
      for (int k = 0; k < 3; ++k) {
        const int v = piece.chart.mesh.faces[f][k];
        EXPECT_EQ(piece.uv[v], corners.at(source)[k]);
        EXPECT_EQ(piece.chart.mesh.positions[v], chart.chart.mesh.positions[chart.chart.vertex_source[piece.chart.vertex_source[v]]]);
      }
    }
  }
  EXPECT_EQ(seen.size(), corners.size());
  for (const auto& [face, count] : seen) EXPECT_EQ(count, 1) << "face " << face;
}

TEST(ChartSlicing, CutsAStripIntoDisksThatKeepEveryFaceAndItsUv) {
  const ChartUV strip = fixtures::flat_chart(shapes::grid(60, 6, 6.0, 1.0), 0.7, 0.4);
  ASSERT_GT(outline_aspect(strip), 5.5);
  const SlicedCharts sliced = slice_long_charts({strip}, {});
  EXPECT_EQ(sliced.sliced, 1);
  ASSERT_EQ(sliced.charts.size(), 6u);  // round(6): the aspect of the strip
  ASSERT_EQ(sliced.parent, std::vector<int>(6, 0));
  for (const ChartUV& piece : sliced.charts) EXPECT_LT(outline_aspect(piece), 1.5);
  expect_pieces_keep_every_face(strip, sliced.charts);
}

TEST(ChartSlicing, LeavesSquareSmallAndHoledChartsWhole) {
  const ChartUV square = fixtures::flat_chart(shapes::grid(8, 8, 1.0, 1.0), 1.0, 0.2);
  const ChartUV strip = fixtures::flat_chart(shapes::grid(60, 6, 3.0, 0.3), 1.0, 0.0);
  // A square 40 times the strip's area: the strip holds under 3 % of the atlas.
  const ChartUV large = fixtures::flat_chart(shapes::grid(8, 8, 6.0, 6.0), 1.0, 0.0);
  SlicedCharts sliced = slice_long_charts({square, large, strip}, {});
  EXPECT_EQ(sliced.sliced, 0);
  EXPECT_EQ(sliced.charts.size(), 3u);
  EXPECT_EQ(sliced.parent, (std::vector<int>{0, 1, 2}));

  // Alone, the strip is sliced, unless slicing is off or its 720 faces are too few for two pieces.
  EXPECT_EQ(slice_long_charts({strip}, {}).sliced, 1);
  EXPECT_EQ(slice_long_charts({strip}, {.min_aspect = 0.0}).sliced, 0);
  EXPECT_EQ(slice_long_charts({strip}, {.min_piece_faces = 361}).sliced, 0);

  // A hole inside what would be one piece: that piece is an annulus, so the strip stays whole.
  Mesh holed = shapes::grid(60, 6, 6.0, 1.0);
  std::erase_if(holed.faces, [&](const Face& face) {
    const Vec3 centre = (holed.positions[face[0]] + holed.positions[face[1]] + holed.positions[face[2]]) / 3.0;
    return centre.x() > 2.3 && centre.x() < 2.7 && centre.y() > 0.3 && centre.y() < 0.7;
  });
  const ChartUV annulus = fixtures::flat_chart(std::move(holed), 1.0, 0.0);
  sliced = slice_long_charts({annulus}, {});
  EXPECT_EQ(sliced.sliced, 0);
  ASSERT_EQ(sliced.charts.size(), 1u);
  EXPECT_EQ(sliced.charts[0].chart.mesh.faces, annulus.chart.mesh.faces);
}

// A 1.5 × 1 rectangle: w = (1.5 − 1) / 2 = 0.25 comes off one end, so the pieces are 1.25 × 1 and
// 0.25 × 1 (grid columns of 0.05: the cut falls between two of them).
TEST(ChartSlicing, CutsAnEndStripThatCompletesTheSquare) {
  const ChartUV chart = fixtures::flat_chart(shapes::grid(30, 20, 1.5, 1.0), 0.6, 0.3);
  ASSERT_NEAR(outline_aspect(chart), 1.5, 1e-6);
  const SlicedCharts sliced = cut_end_strips({chart}, {});
  EXPECT_EQ(sliced.sliced, 1);
  EXPECT_EQ(sliced.pieces, std::vector<int>{2});
  ASSERT_EQ(sliced.charts.size(), 2u);
  std::vector<double> lengths;  // of each piece's long side, in the grid's units
  for (const ChartUV& piece : sliced.charts) {
    const PreparedChart prepared = prepare_chart(piece, 0, ChartScale::Keep, ChartRotation::Free, 1, 1.0);
    lengths.push_back(prepared.frames.front().extent.maxCoeff() / 0.6);
  }
  std::sort(lengths.begin(), lengths.end());
  EXPECT_NEAR(lengths[0], 1.0, 1e-6);   // the strip: 0.25 × 1, its long side the rectangle's short one
  EXPECT_NEAR(lengths[1], 1.25, 1e-6);  // the rest
  expect_pieces_keep_every_face(chart, sliced.charts);

  // Too short for a strip, too small a share, or strips or slicing off: kept whole.
  const ChartUV nearly_square = fixtures::flat_chart(shapes::grid(22, 20, 1.1, 1.0), 1.0, 0.0);
  EXPECT_EQ(cut_end_strips({nearly_square}, {}).sliced, 0);
  EXPECT_EQ(cut_end_strips({chart, chart, chart}, {}).sliced, 0);  // each holds a third
  EXPECT_EQ(cut_end_strips({chart, chart, chart}, {.strip_area_share = 0.3}).sliced, 3);
  EXPECT_EQ(cut_end_strips({chart}, {.strip_area_share = 0.0}).sliced, 0);
  EXPECT_EQ(cut_end_strips({chart}, {.min_aspect = 0.0}).sliced, 0);
}

// Packed alone, the rectangle fills 1 / 1.5 of its square; with the strip laid along the rest the
// two nearly fill a square of side 1.25.
TEST(ChartSlicing, AnEndStripPacksADominantChartDenser) {
  const ChartUV chart = fixtures::flat_chart(shapes::grid(30, 20, 1.5, 1.0), 0.6, 0.3);
  const GridPacker packer(GridPackerOptions{});
  Progress quiet;
  std::vector<ChartUV> whole = {chart};
  const nlohmann::json plain = packer.pack(whole, quiet);
  std::vector<ChartUV> charts = {chart};
  std::vector<int> component = {0};
  const nlohmann::json sliced = pack_slicing_long_charts(packer, {}, charts, component, quiet);
  EXPECT_EQ(sliced["sliced_charts"], 1);
  EXPECT_EQ(charts.size(), 2u);
  EXPECT_EQ(component, (std::vector<int>{0, 0}));
  EXPECT_LT(plain["efficiency"].get<double>(), 0.68);
  EXPECT_GT(sliced["efficiency"].get<double>(), 0.85);
}

TEST(ChartSlicing, BadOptionsAreConfigErrors) {
  for (const char* text : {"{slice_aspect: 0.5}", "{slice_area_share: 2}", "{slice_max_pieces: 1}",
                           "{slice_min_piece_faces: 0}", "{slice_min_gain: -1}", "{slice_aspect: many}",
                           "{slice_strip_area_share: 1.5}", "{slice_strip_aspect: 0.9}"}) {
    YAML::Node section = YAML::Load(text);
    EXPECT_THROW(take_chart_slicing_options(section), ConfigError) << text;
  }
  YAML::Node section = YAML::Load("{name: grid, gutter: 4, slice_aspect: 3, slice_max_pieces: 4}");
  const ChartSlicingOptions options = take_chart_slicing_options(section);
  EXPECT_EQ(options.min_aspect, 3.0);
  EXPECT_EQ(options.max_pieces, 4);
  EXPECT_FALSE(section["slice_aspect"]);
  EXPECT_EQ(section["gutter"].as<int>(), 4);
}

MeshInput torus_input(std::vector<double>& positions, std::vector<int>& indices) {
  const Mesh torus = shapes::torus(3.0, 0.6, 96, 16);
  for (const Vec3& p : torus.positions) positions.insert(positions.end(), {p.x(), p.y(), p.z()});
  for (const Face& f : torus.faces) indices.insert(indices.end(), {f[0], f[1], f[2]});
  return {positions, indices, {}, "torus"};
}

// A torus becomes one chart, a strip about as long as the torus is round: sliced, it packs far
// denser with the same map, every face still in one chart.
TEST(ChartSlicing, AnUnrolledTorusPacksDenserSliced) {
  std::vector<double> positions;
  std::vector<int> indices;
  const MeshInput input = torus_input(positions, indices);
  UnwrapSettings whole, sliced;
  whole.config.overrides = {"quality.image_error.enabled=false", "packer.slice_aspect=0"};
  sliced.config.overrides = {"quality.image_error.enabled=false"};
  const UnwrapResult a = unwrap(input, whole), b = unwrap(input, sliced);
  const nlohmann::json ra = nlohmann::json::parse(a.report), rb = nlohmann::json::parse(b.report);
  ASSERT_EQ(ra["charts"], 1);
  EXPECT_EQ(ra["packing"]["sliced_charts"], 0);
  EXPECT_EQ(rb["packing"]["sliced_charts"], 1);
  EXPECT_GE(rb["charts"].get<int>(), 2);
  EXPECT_GT(rb["packing"]["efficiency"].get<double>(), 1.5 * ra["packing"]["efficiency"].get<double>());
  EXPECT_EQ(rb["stretch"]["flipped"], 0);
  // The same map, each piece scaled to its own surface area: the stretch hardly changes.
  EXPECT_NEAR(rb["stretch"]["gl_mean_E"].get<double>(), ra["stretch"]["gl_mean_E"].get<double>(),
              0.01 * ra["stretch"]["gl_mean_E"].get<double>());
  // Every triangle is in one of the charts reported.
  ASSERT_EQ(3 * b.chart.size(), indices.size());
  for (int chart : b.chart) {
    EXPECT_GE(chart, 0);
    EXPECT_LT(chart, rb["charts"].get<int>());
  }
}

// The whole and the sliced layouts are packed at once: the same atlas for one and two threads,
// and the packing stage's reported fraction never goes back.
TEST(ChartSlicing, SlicedAtlasIsTheSameForOneAndTwoThreads) {
  std::vector<double> positions;
  std::vector<int> indices;
  const MeshInput input = torus_input(positions, indices);
  std::vector<UnwrapResult> results;
  for (int threads : {1, 2}) {
    UnwrapSettings settings;
    settings.config.overrides = {"quality.image_error.enabled=false"};
    settings.threads = threads;
    double last_packing = 0.0;
    bool backwards = false;
    settings.progress = [&](std::string_view stage, double fraction) {
      if (stage == "packing") {
        backwards = backwards || fraction < last_packing;
        last_packing = fraction;
      }
      return true;
    };
    results.push_back(unwrap(input, settings));
    EXPECT_FALSE(backwards) << threads << " threads";
    EXPECT_EQ(last_packing, 1.0);
  }
  EXPECT_EQ(nlohmann::json::parse(results[1].report)["packing"]["sliced_charts"], 1);
  EXPECT_EQ(results[0].uv, results[1].uv);
  EXPECT_EQ(results[0].uv_faces, results[1].uv_faces);
  EXPECT_EQ(results[0].chart, results[1].chart);
}

}  // namespace
}  // namespace fa
