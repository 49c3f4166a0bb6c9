#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/parameterizer.hpp"

namespace fa {
namespace {

TEST(Floater, ReproducesAPlanarDiskUpToScale) {
  // A flat disk whose boundary is already an arc-length-spaced circle: Floater's weights reproduce
  // linear functions, so the map is the input scaled to the circle of the same area.
  const Mesh mesh = shapes::disk(5, 24);
  const std::vector<Vec2> uv = floater_parameterization(mesh, "disk");
  const double radius = std::sqrt(surface_area(mesh) / std::numbers::pi);
  EXPECT_NEAR(uv[0].norm(), 0.0, 1e-9);  // the centre stays at the centre
  for (int v = 0; v < mesh.num_vertices(); ++v)
    EXPECT_NEAR(uv[v].norm(), radius * mesh.positions[v].norm(), 1e-9) << v;
  for (const Face& t : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      EXPECT_NEAR((uv[a] - uv[b]).norm(), radius * (mesh.positions[a] - mesh.positions[b]).norm(), 1e-9);
    }
}

TEST(Floater, CurvedDiskHasNoFlipsAndBoundaryOnCircle) {
  Mesh mesh = shapes::grid(20, 14, 2.0, 1.4);
  for (Vec3& p : mesh.positions) p.z() = 0.4 * std::sin(3.0 * p.x()) * std::cos(2.0 * p.y());
  const std::vector<Vec2> uv = floater_parameterization(mesh, "wavy");
  const EmbeddingCheck check = check_embedding(TrackedMesh::from_input(mesh), uv);
  EXPECT_TRUE(check.ok()) << check.describe();
  const Topology topology = build_topology(mesh);
  const double radius = std::sqrt(surface_area(mesh) / std::numbers::pi);
  const std::vector<std::vector<int>> loops = boundary_loops(mesh, topology);
  for (int v : loops[0]) EXPECT_NEAR(uv[v].norm(), radius, 1e-9);
  for (const Face& t : mesh.faces) EXPECT_GT(signed_uv_area(uv, t), 0.0);
}

TEST(Floater, RejectsNonDisksNamingTheChart) {
  try {
    floater_parameterization(shapes::open_cylinder(1.0, 2.0, 16, 4), "chart 7");
    FAIL() << "a cylinder is not a disk";
  } catch (const TopologyError& error) {
    EXPECT_NE(std::string(error.what()).find("chart 7"), std::string::npos);
  }
  EXPECT_THROW(floater_parameterization(shapes::cube(2), "closed"), TopologyError);
}

TEST(Floater, DegenerateOneRingIsASolverError) {
  Mesh mesh = shapes::grid(2, 2);
  mesh.positions[4] = mesh.positions[1];  // the interior vertex collapses onto a neighbour
  try {
    floater_parameterization(mesh, "collapsed");
    FAIL() << "zero-length edge";
  } catch (const SolverError& error) {
    EXPECT_NE(std::string(error.what()).find("collapsed"), std::string::npos);
  }
}

TEST(Floater, RegisteredAsTheBaselineParameterizer) {
  register_solvers();
  const auto parameterizer = ParameterizerRegistry::instance().create(YAML::Load("floater"), "parameterizer");
  Chart chart;
  static_cast<TrackedMesh&>(chart) = TrackedMesh::from_input(shapes::disk(3, 12));
  Progress progress;
  const ChartUV result = parameterizer->parameterize(chart, "c0", 1, progress);
  ASSERT_EQ(result.uv.size(), chart.mesh.positions.size());
  EXPECT_TRUE(check_embedding(result.chart, result.uv).ok());
}

}  // namespace
}  // namespace fa
