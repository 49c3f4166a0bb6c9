#include "solvers/optimize/coarse_to_fine.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "core/topology.hpp"
#include "metrics/register.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/optimize/projected_newton.hpp"
#include "solvers/unfold/unfolding_objective.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

UnfoldingDomain floater_domain(const Chart& chart) {
  return make_unfolding_domain(chart, floater_parameterization(chart.mesh, "chart"), ScaffoldOptions{},
                               "chart");
}

CoarseToFineOptions small_charts_too() {
  CoarseToFineOptions options;
  options.min_triangles = 1000;
  return options;
}

CoarseToFineOptions small_charts_too(CoarseLevelKind kind) {
  CoarseToFineOptions options = small_charts_too();
  options.level = kind;
  return options;
}

CoarseToFineOptions affine_prolongation() {
  CoarseToFineOptions options = small_charts_too();
  options.prolongation = ProlongationKind::Affine;
  return options;
}

double energy_of(const UnfoldingDomain& domain) { return UnfoldingObjective(domain, *green_lagrange()).total(); }

int flipped_chart_triangles(const UnfoldingDomain& domain) {
  int flipped = 0;
  for (int t = 0; t < domain.num_chart_triangles; ++t) {
    const Face& f = domain.triangles[t];
    flipped += !is_well_oriented({domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]});
  }
  return flipped;
}

// Floater's domain of a chart and its edge-collapse coarse level, unfolded to the coarse optimum.
struct TwoLevels {
  UnfoldingDomain fine;
  std::optional<CoarseLevel> coarse;
  std::vector<Vec2> coarse_start;  //!< the coarse level's map before it was unfolded
};

TwoLevels two_levels(const Chart& chart, const StretchMetric& metric) {
  TwoLevels levels{floater_domain(chart), std::nullopt, {}};
  levels.coarse = make_coarse_level(levels.fine, small_charts_too());
  if (!levels.coarse) return levels;
  levels.coarse_start = levels.coarse->domain.uv;
  Progress quiet;
  ProjectedNewtonOptimizer(ProjectedNewtonOptions{}).optimize(levels.coarse->domain, metric, 1, quiet);
  return levels;
}

// The finger (its tip compressed by e^-3 in Floater's map, as segmentation's protrusions are) and
// the patch with a filled hole, by name.
std::vector<std::pair<std::string, TwoLevels>> finger_and_patch(const StretchMetric& metric) {
  std::vector<std::pair<std::string, TwoLevels>> levels;
  levels.emplace_back("finger", two_levels(finger(40, 60, 3.0), metric));
  levels.emplace_back("patch", two_levels(wavy_patch_with_filled_hole(30), metric));
  return levels;
}

TEST(CoarseToFine, EdgeCollapseLevelKeepsTheChartsOwnVerticesAndHoles) {
  const Chart chart = wavy_patch_with_filled_hole(30);  // 1800 faces, a filled hole
  const UnfoldingDomain fine = floater_domain(chart);
  ASSERT_FALSE(fine.filler_only_vertices.empty());
  const std::optional<CoarseLevel> coarse = make_coarse_level(fine, small_charts_too(CoarseLevelKind::EdgeCollapse));
  ASSERT_TRUE(coarse.has_value());
  EXPECT_TRUE(domain_is_embedded(coarse->domain));
  const int fine_vertices = fine.num_chart_vertices - static_cast<int>(fine.filler_only_vertices.size());
  const int coarse_vertices = static_cast<int>(coarse->fine_vertex.size());
  EXPECT_LT(coarse_vertices, fine_vertices / 5);
  EXPECT_GT(coarse_vertices, fine_vertices / 20);
  std::vector<char> kept(fine.num_chart_vertices, 0);
  for (int c = 0; c < coarse_vertices; ++c) {
    const int v = coarse->fine_vertex[c];
    kept[v] = 1;
    EXPECT_EQ(coarse->domain.positions[c], fine.positions[v]);
    EXPECT_EQ(coarse->domain.uv[c], fine.uv[v]);  // the initial map's restriction
  }
  std::vector<char> outer(fine.num_chart_vertices, 0);
  for (int v : fine.outer_boundary) outer[v] = 1;
  for (const auto& e : fine.constraint_edges)
    for (int v : e)
      if (!outer[v]) {
        EXPECT_TRUE(kept[v]) << "hole boundary vertex " << v << " collapsed";
      }
  for (int v : fine.filler_only_vertices) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(coarse->corners[v][k], 0);
      sum += coarse->weights[v][k];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(CoarseToFine, ProlongingTheCoarseOptimumIsFlipFreeAndBelowFloatersEnergy) {
  // The finger's tip is compressed by e^-3 in Floater's map, as segmentation's protrusions are:
  // barycentric coordinates in the coarse triangles alone carry that distortion over.
  register_metrics();
  const Chart finger_chart = finger(40, 60, 3.0);
  const Chart patch = wavy_patch_with_filled_hole(30);
  for (const Chart* chart : {&finger_chart, &patch})
    for (CoarseLevelKind kind : {CoarseLevelKind::EdgeCollapse, CoarseLevelKind::Delaunay})
      for (ProlongationKind prolongation : {ProlongationKind::Affine, ProlongationKind::MeanValue}) {
        SCOPED_TRACE(chart == &patch ? "patch" : "finger");
        SCOPED_TRACE(kind == CoarseLevelKind::Delaunay ? "delaunay" : "edge collapse");
        SCOPED_TRACE(prolongation == ProlongationKind::Affine ? "affine" : "mean value");
        UnfoldingDomain fine = floater_domain(*chart);
        const double floater_energy = energy_of(fine);
        CoarseToFineOptions options = small_charts_too(kind);
        options.prolongation = prolongation;
        std::optional<CoarseLevel> coarse = make_coarse_level(fine, options);
        ASSERT_TRUE(coarse.has_value());
        Progress quiet;
        ProjectedNewtonOptimizer(ProjectedNewtonOptions{}).optimize(coarse->domain, *green_lagrange(), 1, quiet);
        ASSERT_TRUE(prolong(*coarse, fine, *green_lagrange(), options));
        EXPECT_TRUE(domain_is_embedded(fine));
        // On the patch the carried-over map is close to the optimum already; on the finger, where
        // the coarse level cannot follow the tip's curvature, it is only below Floater's.
        EXPECT_LT(energy_of(fine), (chart == &patch ? 0.01 : 0.9) * floater_energy);
      }
}

TEST(CoarseToFine, TheAffineProlongationKeepsTheCoarseOptimum) {
  // Every fine vertex of the edge-collapse level lies in a coarse triangle of the initial map, but
  // for the outer boundary's and those between it and the coarse boundary edges; carried over by
  // the coarse optimum's piecewise-affine map, the fine map keeps the coarse vertices where the
  // optimum put them (untangle() moves only corners of flipped triangles and their neighbours)
  // and starts near the coarse optimum's energy, far below the mean-value prolongation's.
  const std::unique_ptr<StretchMetric> metric = green_lagrange();
  for (auto& [name, levels] : finger_and_patch(*metric)) {
    SCOPED_TRACE(name);
    UnfoldingDomain& fine = levels.fine;
    const std::optional<CoarseLevel>& coarse = levels.coarse;
    ASSERT_TRUE(coarse.has_value());
    std::vector<char> coarse_vertex(fine.num_chart_vertices, 0), outer(fine.num_chart_vertices, 0);
    for (int v : coarse->fine_vertex) coarse_vertex[v] = 1;
    for (int v : fine.outer_boundary) outer[v] = 1;
    int located = 0, inner = 0;
    for (int v = 0; v < fine.num_chart_vertices; ++v) {
      if (coarse_vertex[v] || outer[v] || !fine.movable[v]) continue;
      ++inner;
      if (coarse->corners[v][0] < 0) continue;
      ++located;
      Vec2 p = Vec2::Zero();
      double sum = 0.0;
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(coarse->weights[v][k], -1e-9);
        sum += coarse->weights[v][k];
        p += coarse->weights[v][k] * levels.coarse_start[coarse->corners[v][k]];
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
      EXPECT_LT((p - fine.uv[v]).norm(), 1e-9 * (1.0 + fine.uv[v].norm()));  // reproduces the initial map
    }
    EXPECT_GT(located, 0.9 * inner);

    const double coarse_energy = UnfoldingObjective(coarse->domain, *metric).total();
    UnfoldingDomain mean_value = fine;
    ASSERT_TRUE(prolong(*coarse, fine, *metric, affine_prolongation()));
    ASSERT_TRUE(prolong(*coarse, mean_value, *metric, CoarseToFineOptions{}));
    EXPECT_TRUE(domain_is_embedded(fine));
    EXPECT_EQ(flipped_chart_triangles(fine), 0);
    int kept = 0;
    for (size_t c = 0; c < coarse->fine_vertex.size(); ++c) kept += fine.uv[coarse->fine_vertex[c]] == coarse->domain.uv[c];
    EXPECT_GT(kept, 0.95 * static_cast<double>(coarse->fine_vertex.size()));
    // Measured: the finger 17 times its coarse optimum (136, the tip strained) and 0.09 times the
    // mean-value start; the patch, whose coarse optimum is nearly unstrained (0.067), 740 and 0.53
    // times: there only the comparison with the mean-value start says much.
    if (name == "finger") {
      EXPECT_LT(energy_of(fine), 25.0 * coarse_energy);
      EXPECT_LT(energy_of(fine), 0.2 * energy_of(mean_value));
    } else {
      EXPECT_LT(energy_of(fine), 0.75 * energy_of(mean_value));
    }
  }
}


TEST(CoarseToFine, UntangleMendsAFoldAndMovesOnlyVerticesNearIt) {
  // The fold of RepairFlipsMendsAFoldAndBarelyMovesTheRest: what untangle() does not need to move
  // stays exactly where it was.
  UnfoldingDomain domain = unit_square_to_itself();
  const std::vector<Vec2> before = domain.uv;
  EXPECT_TRUE(untangle(domain, *green_lagrange(), 10));  // nothing to mend: nothing moves
  EXPECT_EQ(domain.uv, before);
  const int centre = centre_of_square(domain);
  ASSERT_GE(centre, 0);
  domain.uv[centre] += Vec2(0.08, 0.06);  // 1.6 and 1.2 grid spacings
  ASSERT_GT(flipped_chart_triangles(domain), 0);
  UnfoldingDomain stopped = domain;
  EXPECT_FALSE(untangle(stopped, *green_lagrange(), 0));
  ASSERT_TRUE(untangle(domain, *green_lagrange(), 50));
  EXPECT_TRUE(domain_is_embedded(domain));
  int moved = 0;
  for (int v = 0; v < static_cast<int>(domain.uv.size()); ++v) {
    if (domain.uv[v] == before[v] || v == centre) continue;
    ++moved;
    EXPECT_LT((domain.positions[v] - domain.positions[centre]).norm(), 0.2) << "vertex " << v;
  }
  EXPECT_LT(moved, 40);
}

TEST(CoarseToFine, AnEarWhoseShapeWouldCrossTheBoundaryKeepsItsPlace) {
  // A strip with three ears on its top side. Ear A's 3D tip leans over into ear B: laid out by its
  // 3D shape, A's edge crosses B's, which would fail the scaffold and the whole prolongation.
  // Ear C, away from them, gets its 3D shape (its tip 0.6 above its base edge, off the plane).
  Mesh mesh = shapes::grid(6, 1, 6.0, 1.0);
  auto top_vertex = [&](double x) {
    for (int v = 0; v < mesh.num_vertices(); ++v)
      if (mesh.positions[v] == Vec3(x, 1.0, 0.0)) return v;
    return -1;
  };
  std::vector<Vec2> initial;
  for (const Vec3& p : mesh.positions) initial.emplace_back(p.x(), p.y());
  auto add_ear = [&](double left, const Vec3& tip, const Vec2& tip_uv) {
    const int l = top_vertex(left), r = top_vertex(left + 1.0);
    mesh.positions.push_back(tip);
    initial.push_back(tip_uv);
    mesh.faces.push_back({l, r, mesh.num_vertices() - 1});
    return mesh.num_vertices() - 1;
  };
  const int a = add_ear(1.0, {2.5, 1.1, 0.0}, {1.5, 1.05});
  const int b = add_ear(2.0, {2.5, 2.0, 0.0}, {2.5, 2.0});
  const int c = add_ear(4.0, {4.5, 1.0, 0.6}, {4.5, 1.05});
  UnfoldingDomain domain = make_unfolding_domain(chart_of(mesh), initial, ScaffoldOptions{}, "ears");
  ASSERT_TRUE(crossing_segment_pairs(domain.uv, domain.constraint_edges).empty());
  UnfoldingDomain leaning = domain;
  leaning.uv[a] = Vec2(2.5, 1.1);  // A's tip at its 3D shape over its base edge
  ASSERT_FALSE(crossing_segment_pairs(leaning.uv, leaning.constraint_edges).empty());

  shape_ears(domain);
  EXPECT_TRUE(crossing_segment_pairs(domain.uv, domain.constraint_edges).empty());
  EXPECT_EQ(domain.uv[a], Vec2(1.5, 1.05));
  EXPECT_NEAR((domain.uv[b] - Vec2(2.5, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((domain.uv[c] - Vec2(4.5, 1.6)).norm(), 0.0, 1e-12);
}

TEST(CoarseToFine, AFillerVertexThatLeftTheScaffoldDoesNotStopTheMeanValueProlongation) {
  // A filler-only vertex squeezed thin leaves the scaffold for good (retriangulate_scaffold): it
  // stays movable but lies in no triangle, so it has no weights of its own (armadillo_86k's charts
  // 11 and 12 once fell back to Floater's map for it).
  const std::unique_ptr<StretchMetric> metric = green_lagrange();
  UnfoldingDomain fine = floater_domain(wavy_patch_with_filled_hole(30));
  ASSERT_FALSE(fine.filler_only_vertices.empty());
  const int dropped = fine.filler_only_vertices.front();
  fine.filler_only_vertices.erase(fine.filler_only_vertices.begin());
  retriangulate_scaffold(fine);
  ASSERT_EQ(fine.vertex_triangles.row_size(dropped), 0);
  ASSERT_TRUE(fine.movable[dropped]);
  std::optional<CoarseLevel> coarse = make_coarse_level(fine, small_charts_too());
  ASSERT_TRUE(coarse.has_value());
  Progress quiet;
  ProjectedNewtonOptimizer(ProjectedNewtonOptions{}).optimize(coarse->domain, *metric, 1, quiet);
  ASSERT_TRUE(prolong(*coarse, fine, *metric, small_charts_too()));
  EXPECT_TRUE(domain_is_embedded(fine));
}

TEST(CoarseToFine, RelaxingTheInsideByArapLowersTheCarriedOverEnergyOrLeavesTheMap) {
  const std::unique_ptr<StretchMetric> metric = green_lagrange();
  for (auto& [name, levels] : finger_and_patch(*metric)) {
    SCOPED_TRACE(name);
    UnfoldingDomain& fine = levels.fine;
    ASSERT_TRUE(levels.coarse.has_value());
    ASSERT_TRUE(prolong(*levels.coarse, fine, *metric, CoarseToFineOptions{}));
    const UnfoldingObjective objective(fine, *metric);
    const double carried_over = objective.total();
    const std::vector<Vec2> before = fine.uv;
    EXPECT_FALSE(relax_inside_by_arap(fine, objective, 0, 2));
    EXPECT_EQ(fine.uv, before);
    const bool relaxed = relax_inside_by_arap(fine, objective, 10, 2);
    EXPECT_TRUE(domain_is_embedded(fine));
    if (!relaxed) {
      EXPECT_EQ(fine.uv, before);
      continue;
    }
    EXPECT_LT(objective.total(), carried_over);
  }
  // The finger's carried-over map is strained all along (the coarse level cannot follow the tip's
  // curvature): the relaxation removes most of it.
  TwoLevels levels = std::move(finger_and_patch(*metric)[0].second);
  UnfoldingDomain& fine = levels.fine;
  ASSERT_TRUE(levels.coarse.has_value());
  ASSERT_TRUE(prolong(*levels.coarse, fine, *metric, CoarseToFineOptions{}));
  const UnfoldingObjective objective(fine, *metric);
  const double carried_over = objective.total();
  ASSERT_TRUE(relax_inside_by_arap(fine, objective, 10, 2));
  EXPECT_LT(objective.total(), 0.2 * carried_over);
}

TEST(CoarseToFine, RepairFlipsMendsAFoldAndBarelyMovesTheRest) {
  // A flat square mapped to itself, one interior vertex pushed across two of its neighbours.
  UnfoldingDomain domain = unit_square_to_itself();
  const std::vector<Vec2> before = domain.uv;
  EXPECT_TRUE(repair_flips(domain, 1));  // nothing to mend: nothing moves
  EXPECT_EQ(domain.uv, before);
  const int centre = centre_of_square(domain);
  ASSERT_GE(centre, 0);
  domain.uv[centre] += Vec2(0.08, 0.06);  // 1.6 and 1.2 grid spacings
  ASSERT_GT(flipped_chart_triangles(domain), 0);
  // With a ring around the fold, and without (the affine prolongation's last repair): then only
  // the bad triangles' corners take the surface's weights, and the vertices around them, which
  // keep their mean value coordinates in the folded map, follow them further (a third of a grid
  // spacing six spacings away, against a fifth).
  for (const auto& [rings, bound] : {std::pair{1, 0.01}, std::pair{0, 0.025}}) {
    UnfoldingDomain repaired = domain;
    ASSERT_TRUE(repair_flips(repaired, rings)) << rings << " rings";
    EXPECT_TRUE(domain_is_embedded(repaired));
    for (int v = 0; v < repaired.num_chart_vertices; ++v) {
      const double from_centre = (repaired.positions[v] - repaired.positions[centre]).norm();
      if (from_centre > 0.3) {
        EXPECT_LT((repaired.uv[v] - before[v]).norm(), bound) << "vertex " << v << ", " << rings << " rings";
      }
    }
  }
}

TEST(CoarseToFine, RepairFlipsRefusesAComplexThatIsNotADisk) {
  // Convex-combination maps open no fold when an edge has three triangles: such a domain is
  // left to the caller's fallback.
  const Mesh square = shapes::grid(4, 4, 1.0, 1.0);
  std::vector<Vec2> identity;
  for (const Vec3& p : square.positions) identity.push_back(p.head<2>());
  UnfoldingDomain domain = make_unfolding_domain(chart_of(square), identity, ScaffoldOptions{}, "square");
  const Face extra = domain.triangles[0];
  domain.triangles.push_back({extra[0], extra[2], extra[1]});
  domain.update_connectivity();
  EXPECT_FALSE(repair_flips(domain, 1));
}

TEST(CoarseToFine, NoCoarseLevelBelowTheSizeOrForANonConvexBoundary) {
  const Chart chart = wavy_patch_with_filled_hole(30);
  EXPECT_FALSE(make_coarse_level(floater_domain(chart), CoarseToFineOptions{}).has_value());  // 1800 < 4000
  // A flat L-shape mapped to itself.
  const Mesh square = shapes::grid(40, 40, 2.0, 2.0);
  std::vector<int> faces;
  for (int f = 0; f < square.num_faces(); ++f) {
    Vec3 centroid = Vec3::Zero();
    for (int v : square.faces[f]) centroid += square.positions[v] / 3.0;
    if (centroid.x() < 1.0 || centroid.y() < 1.0) faces.push_back(f);
  }
  const Chart l_shape = chart_of(extract_submesh(square, faces).mesh);
  std::vector<Vec2> identity;
  for (const Vec3& p : l_shape.mesh.positions) identity.push_back(p.head<2>());
  const UnfoldingDomain domain = make_unfolding_domain(l_shape, identity, ScaffoldOptions{}, "L");
  ASSERT_GE(domain.num_chart_triangles, 1000);
  EXPECT_FALSE(make_coarse_level(domain, small_charts_too()).has_value());
}

OptimizationReport optimize(UnfoldingDomain& domain, int min_triangles,
                            ProlongationKind prolongation = ProlongationKind::MeanValue) {
  ProjectedNewtonOptions options;
  options.coarse_to_fine.min_triangles = min_triangles;
  options.coarse_to_fine.prolongation = prolongation;
  Progress quiet;
  return ProjectedNewtonOptimizer(options).optimize(domain, *green_lagrange(), 1, quiet);
}

TEST(CoarseToFine, ProjectedNewtonFromTheCoarseLevelIsFlipFreeNoWorseAndSooner) {
  const Chart chart = wavy_patch_with_filled_hole(30);
  UnfoldingDomain plain = floater_domain(chart), coarse_to_fine = plain;
  const OptimizationReport plain_report = optimize(plain, 0);
  for (ProlongationKind prolongation : {ProlongationKind::MeanValue, ProlongationKind::Affine}) {
    SCOPED_TRACE(prolongation == ProlongationKind::Affine ? "affine" : "mean value");
    UnfoldingDomain domain = coarse_to_fine;
    const OptimizationReport report = optimize(domain, 1000, prolongation);
    EXPECT_TRUE(domain_is_embedded(domain));
    EXPECT_DOUBLE_EQ(report.initial_energy, plain_report.initial_energy);  // Floater's map, not the coarse one
    EXPECT_LE(report.final_energy, plain_report.final_energy * (1.0 + 1e-3));
    EXPECT_LT(report.sweeps, plain_report.sweeps);
  }
}

TEST(CoarseToFine, ALargeChartTakesAtMostItsSweepsFromTheAffineStart) {
  const Chart chart = wavy_patch_with_filled_hole(30);
  UnfoldingDomain full = floater_domain(chart), large = full, guarded = full, below = full, default_options = full,
                  uncapped = full, full_start = full;
  const OptimizationReport full_report = optimize(full, 1000);
  ProjectedNewtonOptions options;
  options.coarse_to_fine.min_triangles = 1000;
  options.coarse_to_fine.large = {.min_triangles = 1000,
                                   .capped_triangles = 1000,
                                   .max_sweeps = 2,
                                   .outlier_rounds = 20,
                                   .outlier_passes = 0,
                                   .max_start_ratio = 2.0};
  Progress quiet;
  // Capped only where the start keeps the coarse optimum's quality: this chart's coarse level has
  // 180 triangles, and without the passes of outlier relaxation before the local sweeps its affine
  // start is hundreds of times the coarse optimum (737 times before the local sweeps), so it takes
  // its full iterations.
  const OptimizationReport guarded_report =
      ProjectedNewtonOptimizer(options).optimize(guarded, *green_lagrange(), 1, quiet);
  EXPECT_TRUE(domain_is_embedded(guarded));
  EXPECT_GT(guarded_report.sweeps, 2);
  EXPECT_LT(guarded_report.final_energy, 1.05 * full_report.final_energy);
  // The passes mend that strain: the start comes within the guard, and two iterations end where the
  // full ones do (1.0007 times their optimum; from the strained start below, 2.0 times).
  options.coarse_to_fine.large.outlier_passes = 16;
  UnfoldingDomain passes = full_start;
  const OptimizationReport passes_report =
      ProjectedNewtonOptimizer(options).optimize(passes, *green_lagrange(), 1, quiet);
  EXPECT_TRUE(domain_is_embedded(passes));
  EXPECT_LE(passes_report.sweeps, 2);
  EXPECT_LT(passes_report.final_energy, 1.05 * full_report.final_energy);
  options.coarse_to_fine.large.outlier_passes = 0;

  options.coarse_to_fine.large.max_start_ratio = 1e6;
  const OptimizationReport report = ProjectedNewtonOptimizer(options).optimize(large, *green_lagrange(), 1, quiet);
  EXPECT_TRUE(domain_is_embedded(large));
  EXPECT_LE(report.sweeps, 2);
  EXPECT_LT(report.sweeps, full_report.sweeps);
  // The coarse optimum carried over affinely is already near the full chart's optimum (here 2.0 times it
  // after 2 iterations, on a chart of 1800 triangles whose coarse level has 180).
  EXPECT_LT(report.final_energy, 2.5 * full_report.final_energy);
  EXPECT_LT(report.final_energy, 1e-2 * report.initial_energy);

  // Below the capped size, the same affine start takes its full iterations.
  options.coarse_to_fine.large.capped_triangles = large.num_chart_triangles + 1;
  const OptimizationReport uncapped_report =
      ProjectedNewtonOptimizer(options).optimize(uncapped, *green_lagrange(), 1, quiet);
  EXPECT_TRUE(domain_is_embedded(uncapped));
  EXPECT_GT(uncapped_report.sweeps, 2);
  EXPECT_LT(uncapped_report.final_energy, 1.05 * full_report.final_energy);

  // Below the size, the chart is optimized as before, to the same map.
  options.coarse_to_fine.large.min_triangles = large.num_chart_triangles + 1;
  ProjectedNewtonOptimizer(options).optimize(below, *green_lagrange(), 1, quiet);
  optimize(default_options, 1000);
  EXPECT_EQ(below.uv, default_options.uv);
}

TEST(CoarseToFine, UnknownCoarseLevelIsAConfigError) {
  register_solvers();
  EXPECT_THROW(OptimizerRegistry::instance().create(YAML::Load("{name: projected-newton, coarse_level: octree}"),
                                                    "optimizer"),
               ConfigError);
  EXPECT_THROW(OptimizerRegistry::instance().create(
                   YAML::Load("{name: projected-newton, prolongation_repair_rings: -1}"), "optimizer"),
               ConfigError);
  EXPECT_THROW(OptimizerRegistry::instance().create(
                   YAML::Load("{name: projected-newton, prolongation: barycentric}"), "optimizer"),
               ConfigError);
  for (const char* bad : {"large_chart_triangles: -1", "large_chart_sweeps: -2", "large_chart_outlier_rounds: -1",
                          "large_chart_start_ratio: 0.5", "large_chart_capped_triangles: -1",
                          "large_chart_tolerance: -1", "large_chart_local_hessian: newton",
                          "large_chart_outlier_passes: -1", "large_chart_outlier_pass_gain: 1"})
    EXPECT_THROW(OptimizerRegistry::instance().create(
                     YAML::Load(std::string("{name: projected-newton, ") + bad + "}"), "optimizer"),
                 ConfigError)
        << bad;
  EXPECT_NO_THROW(OptimizerRegistry::instance().create(
      YAML::Load("{name: projected-newton, prolongation: mean-value}"), "optimizer"));
  EXPECT_NO_THROW(OptimizerRegistry::instance().create(
      YAML::Load("{name: projected-newton, large_chart_local_hessian: gauss-newton}"), "optimizer"));
  EXPECT_THROW(OptimizerRegistry::instance().create(
                   YAML::Load("{name: parallel-newton, local_hessian: newton}"), "optimizer"),
               ConfigError);
}

TEST(CoarseToFine, SameMapForOneAndTwoThreads) {
  const Chart chart = wavy_patch_with_filled_hole(30);
  const UnfoldingDomain start = floater_domain(chart);
  std::vector<Vec2> uv[2];
  for (int threads = 1; threads <= 2; ++threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    UnfoldingDomain domain = start;
    optimize(domain, 1000);
    uv[threads - 1] = domain.uv;
  }
  EXPECT_EQ(uv[0], uv[1]);
}

}  // namespace
}  // namespace fa
