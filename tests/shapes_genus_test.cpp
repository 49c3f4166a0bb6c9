#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/shapes_genus.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

void expect_closed_genus(const Mesh& mesh, int genus) {
  const ManifoldDefects defects = find_manifold_defects(mesh, build_topology(mesh));
  EXPECT_TRUE(defects.closed_oriented_manifold());
  const std::vector<ComponentInfo> info = component_info(mesh);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].boundary_loops, 0);
  EXPECT_EQ(info[0].genus, genus);
  EXPECT_GT(signed_volume(mesh), 0.0);  // outward normals
}

TEST(ShapesGenus, HoledPlatesAreClosedWithOneHandlePerHole) {
  for (int layers : {1, 3}) {
    const std::vector<shapes::CellRect> holes = {{1, 1, 3, 2}, {4, 1, 5, 3}, {1, 3, 3, 5}, {4, 4, 6, 5}};
    for (size_t count = 0; count <= holes.size(); ++count) {
      SCOPED_TRACE(count);
      expect_closed_genus(shapes::holed_plate(7, 6, std::span(holes).first(count), 0.5, layers), static_cast<int>(count));
    }
  }
}

TEST(ShapesGenus, PlateVolumeIsExact) {
  const std::vector<shapes::CellRect> holes = {{1, 1, 3, 3}};
  const Mesh plate = shapes::holed_plate(4, 4, holes, 0.5, 2);
  EXPECT_NEAR(signed_volume(plate), (16.0 - 4.0) * 0.5, 1e-12);
}

TEST(ShapesGenus, NamedShapes) {
  for (int resolution : {1, 2, 4}) {
    SCOPED_TRACE(resolution);
    expect_closed_genus(shapes::double_torus(resolution), 2);
    expect_closed_genus(shapes::genus3_plate(resolution), 3);
  }
}

TEST(ShapesGenus, RejectsTouchingHoles) {
  const std::vector<shapes::CellRect> touching = {{1, 1, 3, 3}, {3, 1, 4, 3}};
  EXPECT_THROW(shapes::holed_plate(6, 5, touching, 0.5, 1), InputError);
  const std::vector<shapes::CellRect> at_border = {{0, 1, 2, 2}};
  EXPECT_THROW(shapes::holed_plate(6, 5, at_border, 0.5, 1), InputError);
}

}  // namespace
}  // namespace fa
