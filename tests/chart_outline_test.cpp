#include "solvers/pack/chart_outline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/shapes.hpp"
#include "core/triangle_raster.hpp"
#include "solvers/pack/chart_frame.hpp"
#include "tests/packing_fixtures.hpp"

namespace fa {
namespace {

//! The packer's raster of `chart` in each of its frames at `scale`, and the same drawn triangle by
//! triangle (the definition: every cell an input triangle touches).
void expect_same_cells_as_the_triangles(const ChartUV& chart, double scale) {
  const PreparedChart prepared = prepare_chart(chart, 0, ChartScale::Uniform, ChartRotation::Free, 3, 1.0);
  ASSERT_TRUE(prepared.outline.oriented);
  for (const ChartFrame& frame : prepared.frames) {
    int width = 0, height = 0;
    const std::vector<std::uint8_t> cells = rasterize_frame(chart, prepared, frame, scale, width, height);
    std::vector<std::uint8_t> expected(cells.size(), 0);
    auto local = [&](int v) { return Vec2((frame.linear * chart.uv[v] - frame.origin) * scale); };
    for (int f : prepared.input_faces) {
      const Face& face = chart.chart.mesh.faces[f];
      rasterize_conservative(local(face[0]), local(face[1]), local(face[2]), width, height,
                             [&](int x, int y) { expected[static_cast<size_t>(y) * width + x] = 1; });
    }
    int differ = 0;
    for (size_t i = 0; i < cells.size(); ++i) differ += cells[i] != expected[i];
    EXPECT_EQ(differ, 0) << "scale " << scale << ", " << width << " x " << height << " cells";
  }
}

TEST(ChartOutline, DrawsTheCellsTheTrianglesTouch) {
  // Ellipses, L shapes and bent strips (concave), turned and at several scales.
  for (const ChartUV& chart : fixtures::assorted_charts(9))
    for (double scale : {3.0, 17.0, 60.5}) expect_same_cells_as_the_triangles(chart, scale);
}

TEST(ChartOutline, KeepsAHoleEmpty) {
  // A square with its middle faces removed: the outline has two loops, the hole's inside is free.
  Mesh grid = shapes::grid(6, 6, 6.0, 6.0), ring;
  ring.positions = grid.positions;
  for (const Face& face : grid.faces) {
    const Vec3 centre = (grid.positions[face[0]] + grid.positions[face[1]] + grid.positions[face[2]]) / 3.0;
    if (std::abs(centre.x() - 3.0) > 1.5 || std::abs(centre.y() - 3.0) > 1.5) ring.faces.push_back(face);
  }
  const ChartUV chart = fixtures::flat_chart(std::move(ring), 1.0, 0.0);
  const ChartOutline outline = chart_outline(chart, {[&] {
    std::vector<int> all(chart.chart.mesh.num_faces());
    for (size_t f = 0; f < all.size(); ++f) all[f] = static_cast<int>(f);
    return all;
  }()});
  EXPECT_TRUE(outline.oriented);
  EXPECT_GT(outline.edges.size(), 4u * 6);  // the 24 outer boundary edges and the hole's
  double chain = 0.0;  // oriented and without degenerate triangles: the chain is the boundary
  for (const ChartOutline::Edge& edge : outline.edges)
    chain += (chart.chart.mesh.positions[edge.from] - chart.chart.mesh.positions[edge.to]).norm();
  EXPECT_NEAR(outline.boundary_length, chain, 1e-12);
  EXPECT_GT(outline.boundary_length, 24.0);
  for (double scale : {4.0, 10.0}) expect_same_cells_as_the_triangles(chart, scale);
  const PreparedChart prepared = prepare_chart(chart, 0, ChartScale::Keep, ChartRotation::None, 1, 1.0);
  int width = 0, height = 0;
  const std::vector<std::uint8_t> cells = rasterize_frame(chart, prepared, prepared.frames[0], 10.0, width, height);
  EXPECT_EQ(cells[static_cast<size_t>(30) * width + 30], 0);  // the hole's middle
  EXPECT_EQ(cells[static_cast<size_t>(5) * width + 5], 1);
}

TEST(ChartOutline, AFoldedMapIsNotOutlined) {
  // One triangle turned over: the winding no longer counts the cover, so the packer draws the
  // triangles themselves (and they are all still drawn).
  ChartUV chart = fixtures::flat_chart(shapes::grid(3, 3), 1.0, 0.0);
  std::swap(chart.chart.mesh.faces[4][0], chart.chart.mesh.faces[4][1]);
  std::vector<int> all(chart.chart.mesh.num_faces());
  for (size_t f = 0; f < all.size(); ++f) all[f] = static_cast<int>(f);
  const ChartOutline outline = chart_outline(chart, all);
  EXPECT_FALSE(outline.oriented);
  EXPECT_TRUE(outline.edges.empty());
  EXPECT_NEAR(outline.boundary_length, 4.0, 1e-12);  // the unit square's, folded or not
  const PreparedChart prepared = prepare_chart(chart, 0, ChartScale::Keep, ChartRotation::None, 1, 1.0);
  int width = 0, height = 0;
  const std::vector<std::uint8_t> cells = rasterize_frame(chart, prepared, prepared.frames[0], 8.0, width, height);
  int marked = 0;
  for (std::uint8_t cell : cells) marked += cell;
  EXPECT_EQ(marked, width * height);  // the unit square, every cell touched
}

}  // namespace
}  // namespace fa
