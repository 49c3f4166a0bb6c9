// The baseline stages: disk-cut makes every generated surface one disk; shelf packs charts into
// the unit square without overlap, keeping their winding.

#include <gtest/gtest.h>

#include "core/shapes.hpp"
#include "core/shapes_genus.hpp"
#include "core/topology.hpp"
#include "segmenters/disk_cut.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/pack/shelf_packer.hpp"

namespace fa {
namespace {

struct Shape {
  const char* name;
  Mesh mesh;
  int genus, loops;
};

std::vector<Shape> shapes_to_cut() {
  return {{"disk", shapes::disk(4, 12), 0, 1},
          {"cube", shapes::cube(2), 0, 0},
          {"uv_sphere", shapes::uv_sphere(8, 12), 0, 0},
          {"torus", shapes::torus(2.0, 0.5, 24, 12), 1, 0},
          {"double_torus", shapes::double_torus(), 2, 0},
          {"open_cylinder", shapes::open_cylinder(1.0, 2.0, 16, 4), 0, 2},
          {"genus3_plate", shapes::genus3_plate(), 3, 0}};
}

TEST(DiskCut, EverySurfaceBecomesOneDiskWithAllItsFaces) {
  const DiskCutSegmenter segmenter;
  Progress progress;
  for (const Shape& shape : shapes_to_cut()) {
    SCOPED_TRACE(shape.name);
    const std::vector<ComponentInfo> before = component_info(shape.mesh);
    ASSERT_EQ(before.size(), 1u);
    EXPECT_EQ(before[0].genus, shape.genus);
    EXPECT_EQ(before[0].boundary_loops, shape.loops);
    const Segmentation segmentation = segmenter.segment(shape.mesh, progress);
    ASSERT_EQ(segmentation.charts.size(), 1u);
    const Chart& chart = segmentation.charts[0];
    const std::vector<ComponentInfo> after = component_info(chart.mesh);
    ASSERT_EQ(after.size(), 1u);
    EXPECT_EQ(after[0].euler_characteristic, 1);
    EXPECT_EQ(after[0].boundary_loops, 1);
    // Same faces, in order, with the same positions at their corners.
    ASSERT_EQ(chart.mesh.num_faces(), shape.mesh.num_faces());
    for (int f = 0; f < chart.mesh.num_faces(); ++f) {
      ASSERT_EQ(chart.face_source[f], f);
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(chart.mesh.positions[chart.mesh.faces[f][k]], shape.mesh.positions[shape.mesh.faces[f][k]]);
    }
    if (shape.genus == 0 && shape.loops == 1) {
      EXPECT_TRUE(segmentation.cut_edges.empty());
    }
    // A closed genus-g surface needs at least 2g cut edges.
    EXPECT_GE(static_cast<int>(segmentation.cut_edges.size()), 2 * shape.genus);
  }
}

TEST(DiskCut, RejectsNonManifoldInput) {
  Mesh book;
  book.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
  book.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  Progress progress;
  EXPECT_THROW(DiskCutSegmenter().segment(book, progress), TopologyError);
}

double signed_area(const std::vector<Vec2>& uv, const Face& f) {
  const Vec2 a = uv[f[1]] - uv[f[0]], b = uv[f[2]] - uv[f[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

TEST(ShelfPacker, ChartsLandInTheUnitSquareApartAndUnflipped) {
  std::vector<ChartUV> charts;
  const std::vector<Mesh> disks = {shapes::disk(3, 10, 1.0), shapes::grid(6, 2, 3.0, 0.5), shapes::disk(2, 8, 0.3),
                                   shapes::grid(2, 7, 0.4, 2.5), shapes::open_cone(1.0, 1.0, 12, 3)};
  for (size_t i = 0; i < disks.size(); ++i) {
    ChartUV chart;
    static_cast<TrackedMesh&>(chart.chart) = TrackedMesh::from_input(disks[i]);
    chart.uv = floater_parameterization(disks[i], "chart " + std::to_string(i));
    charts.push_back(std::move(chart));
  }
  const ShelfPackerOptions options{.resolution = 256, .gutter = 3};
  Progress progress;
  const nlohmann::json figures = shelf_pack(charts, options, progress);
  EXPECT_GT(figures["efficiency"].get<double>(), 0.2);
  std::vector<std::array<Vec2, 2>> boxes;
  for (const ChartUV& chart : charts) {
    Vec2 lo = Vec2::Constant(1e9), hi = Vec2::Constant(-1e9);
    for (const Vec2& p : chart.uv) {
      EXPECT_GE(p.minCoeff(), 0.0);
      EXPECT_LE(p.maxCoeff(), 1.0);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    boxes.push_back({lo, hi});
    for (const Face& f : chart.chart.mesh.faces) EXPECT_GT(signed_area(chart.uv, f), 0.0);
  }
  // Bounding boxes at least `gutter` texels apart in x or in y.
  const double gap = options.gutter / static_cast<double>(options.resolution) - 1e-9;
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size(); ++j) {
      const bool apart_x = boxes[i][1].x() + gap <= boxes[j][0].x() || boxes[j][1].x() + gap <= boxes[i][0].x();
      const bool apart_y = boxes[i][1].y() + gap <= boxes[j][0].y() || boxes[j][1].y() + gap <= boxes[i][0].y();
      EXPECT_TRUE(apart_x || apart_y) << i << " and " << j;
    }
  // One texel density: UV area over 3D area is the same for every chart.
  std::vector<double> density;
  for (const ChartUV& chart : charts) {
    double uv = 0.0;
    for (const Face& f : chart.chart.mesh.faces) uv += signed_area(chart.uv, f);
    density.push_back(uv / surface_area(chart.chart.mesh));
  }
  for (double d : density) EXPECT_NEAR(d / density[0], 1.0, 1e-9);
}

}  // namespace
}  // namespace fa
