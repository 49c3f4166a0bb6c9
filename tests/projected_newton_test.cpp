#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <Eigen/Eigenvalues>
#include <omp.h>
#include <tbb/task_arena.h>

#include "core/errors.hpp"
#include "core/shapes.hpp"
#include "metrics/atlas_stats.hpp"
#include "metrics/register.hpp"
#include "solvers/unfold/embedding_check.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/optimize/projected_hessian.hpp"
#include "solvers/optimize/projected_newton.hpp"
#include "solvers/unfold/scaffold_barrier.hpp"
#include "solvers/unfold/scaffold_parameterizer.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

using namespace fixtures;

std::unique_ptr<StretchMetric> metric_named(const std::string& name) {
  register_metrics();
  return StretchMetricRegistry::instance().create(YAML::Node(name), "metric");
}

std::unique_ptr<Parameterizer> make_scaffold(const std::string& optimizer, const std::string& metric) {
  register_solvers();
  YAML::Node node;
  node["name"] = "scaffold";
  node["metric"] = metric;
  node["optimizer"] = YAML::Load(optimizer);
  return ParameterizerRegistry::instance().create(node, "parameterizer");
}

ChartUV run(const Parameterizer& parameterizer, const Chart& chart, OptimizationReport& report) {
  Progress progress;
  return static_cast<const ScaffoldParameterizer&>(parameterizer).parameterize(chart, "chart 7", 1, progress, report);
}

// A random 3D triangle flattened, and a random positively oriented UV triangle.
std::pair<SurfaceTriangle, UVTriangle> random_triangles(std::mt19937& random, double spread) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const SurfaceTriangle surface = flatten_triangle(Vec3(0, 0, 0), Vec3(1.0 + 0.3 * unit(random), 0.2 * unit(random), 0.1),
                                                   Vec3(0.4 * unit(random), 0.8 + 0.3 * unit(random), 0.2 * unit(random)));
  UVTriangle uv = {Vec2(0, 0), surface.q1, surface.q2};
  for (Vec2& p : uv) p += spread * Vec2(unit(random), unit(random));
  if (signed_area(uv) < 0.0) std::swap(uv[1], uv[2]);
  return {surface, uv};
}

// The Hessian of area · energy by central differences of the analytic gradient.
Matrix6 numeric_hessian(const StretchMetric& metric, const SurfaceTriangle& surface, const UVTriangle& uv) {
  Matrix6 hessian;
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    UVTriangle plus = uv, minus = uv;
    plus[i / 2][i % 2] += h;
    minus[i / 2][i % 2] -= h;
    Vector6 gp, gm;
    metric.energy(surface, plus, gp);
    metric.energy(surface, minus, gm);
    hessian.col(i) = surface.area * (gp - gm) / (2.0 * h);
  }
  return 0.5 * (hessian + hessian.transpose());
}

TEST(ProjectedHessian, RotationSvdReconstructsWithRotations) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    Matrix2 f;
    f << unit(random), unit(random), unit(random), unit(random);
    const RotationSvd svd = rotation_svd(f);
    EXPECT_NEAR(svd.u.determinant(), 1.0, 1e-12);
    EXPECT_NEAR(svd.v.determinant(), 1.0, 1e-12);
    EXPECT_LT((svd.u * svd.sigma.asDiagonal() * svd.v.transpose() - f).norm(), 1e-12 * (1.0 + f.norm()));
    EXPECT_GE(svd.sigma[0], std::abs(svd.sigma[1]) - 1e-12);
    EXPECT_EQ(svd.sigma[1] < 0.0, f.determinant() < 0.0);
  }
}

TEST(ProjectedHessian, IsPositiveSemiDefiniteAndExactWhereTheEnergyIsConvex) {
  std::mt19937 random(11);
  for (const char* name : {"green-lagrange", "sander-l2", "symmetric-dirichlet", "conformal-mips", "area-distortion",
                           "exp-symmetric-dirichlet", "arap"}) {
    const auto metric = metric_named(name);
    int convex_cases = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const auto [surface, uv] = random_triangles(random, trial < 150 ? 0.05 : 0.4);
      // The exponential reaches 1e130 on the strongly distorted half, where the finite-difference
      // Hessian it is checked against means nothing; it is checked on the mildly distorted half.
      if (std::string(name) == "exp-symmetric-dirichlet" && trial >= 150) continue;
      const Matrix6 projected = projected_triangle_hessian(*metric, surface, uv);
      const Matrix6 exact = numeric_hessian(*metric, surface, uv);
      const Eigen::SelfAdjointEigenSolver<Matrix6> projected_eigen(projected), exact_eigen(exact);
      const double scale = exact_eigen.eigenvalues().cwiseAbs().maxCoeff();
      EXPECT_GE(projected_eigen.eigenvalues().minCoeff(), -1e-9 * scale) << name;
      // The energy is invariant under translating the triangle: so is its projected Hessian.
      Vector6 translation;
      translation << 1, 0, 1, 0, 1, 0;
      EXPECT_LT((projected * translation).norm(), 1e-6 * scale) << name;
      // Clamping removes negative curvature only: projected − exact is positive semi-definite.
      const Eigen::SelfAdjointEigenSolver<Matrix6> removed(projected - exact);
      EXPECT_GE(removed.eigenvalues().minCoeff(), -1e-5 * scale) << name;
      // Where the true Hessian is positive semi-definite (up to the two translations and, for
      // rotation-invariant energies, no more), the projection must leave it alone.
      if (exact_eigen.eigenvalues().minCoeff() > -1e-7 * scale) {
        ++convex_cases;
        EXPECT_LT((projected - exact).norm(), 1e-4 * scale) << name << " trial " << trial;
      }
    }
    // Sander's density ‖J‖²/2 is never convex in the UVs (it falls as a triangle grows), nor are
    // ‖F‖²/det F (conformal MIPS) and det F + 1/det F (area distortion): det F is an indefinite
    // quadratic form of F = J⁻¹, which is linear in the UVs.
    const std::string never_convex[] = {"sander-l2", "conformal-mips", "area-distortion"};
    if (std::find(std::begin(never_convex), std::end(never_convex), name) == std::end(never_convex)) {
      EXPECT_GT(convex_cases, 0) << name;
    }
  }
}

TEST(ProjectedHessian, AbsoluteFilterMirrorsWhatClampingRemoves) {
  // Clamping adds N = Σ |λ| q qᵀ over the negative modes to the exact Hessian H; absolute values
  // add 2N. A UV triangle at half its 3D size has a concave twist mode under Green-Lagrange (the
  // energy falls as the triangle grows), one at its own shape none.
  const auto metric = metric_named("green-lagrange");
  const SurfaceTriangle surface = flatten_triangle(Vec3(0, 0, 0), Vec3(1.0, 0.1, 0.0), Vec3(0.3, 0.9, 0.2));
  const UVTriangle same = {Vec2(0, 0), surface.q1, surface.q2};
  const UVTriangle half = {Vec2(0, 0), 0.5 * surface.q1, 0.5 * surface.q2};
  const Matrix6 exact = numeric_hessian(*metric, surface, half);
  const Matrix6 clamped = projected_triangle_hessian(*metric, surface, half, EigenvalueFilter::Clamp);
  const Matrix6 absolute = projected_triangle_hessian(*metric, surface, half, EigenvalueFilter::Absolute);
  const double scale = exact.norm();
  EXPECT_LT(Eigen::SelfAdjointEigenSolver<Matrix6>(exact).eigenvalues().minCoeff(), -1e-3 * scale);
  EXPECT_GT((clamped - exact).norm(), 1e-3 * scale);
  EXPECT_LT(((absolute - exact) - 2.0 * (clamped - exact)).norm(), 1e-5 * scale);
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Matrix6>(absolute).eigenvalues().minCoeff(), -1e-9 * scale);
  const Matrix6 at_rest_clamped = projected_triangle_hessian(*metric, surface, same, EigenvalueFilter::Clamp);
  const Matrix6 at_rest_absolute = projected_triangle_hessian(*metric, surface, same, EigenvalueFilter::Absolute);
  EXPECT_LT((at_rest_absolute - at_rest_clamped).norm(), 1e-9 * at_rest_clamped.norm());
}

TEST(ProjectedNewton, EveryEigenvalueFilterUnfoldsACurvedChartWithoutFlips) {
  // A finger (a closed tube end): the one fixture of these on which the adaptive rule meets steps
  // that fall short of the model and switches, so each rule takes a path of its own.
  const Chart chart = finger(20, 30, 2.0);
  OptimizationReport clamp;
  const ChartUV reference = run(*make_scaffold("projected-newton", "green-lagrange"), chart, clamp);
  ASSERT_TRUE(check_embedding(reference.chart, reference.uv).ok());
  for (const char* rule : {"absolute", "adaptive"}) {
    OptimizationReport report;
    const ChartUV result =
        run(*make_scaffold(std::string("{name: projected-newton, eigenvalue_filter: ") + rule + "}", "green-lagrange"),
            chart, report);
    EXPECT_TRUE(result.warnings.empty()) << rule;
    EXPECT_TRUE(check_embedding(result.chart, result.uv).ok()) << rule;
    EXPECT_NE(report.final_energy, clamp.final_energy) << rule << ": the rule changed nothing";
    // The same optimum, within the relative tolerance's reach, from another path.
    EXPECT_NEAR(report.final_energy, clamp.final_energy, 0.02 * clamp.final_energy) << rule;
    EXPECT_LT(report.final_energy, 0.01 * report.initial_energy) << rule;
  }
}

TEST(ProjectedNewton, StronglyCompressedStripUnfoldsToAnIsometryQuickly) {
  // Floater's circle squeezes a 12 × 1 strip hard (GL in the thousands); the Newton steps are
  // lengthened where the energy keeps falling, so a few dozen iterations suffice.
  const Chart chart = chart_of(shapes::grid(48, 4, 12.0, 1.0));
  const ChartUV floater{chart, floater_parameterization(chart.mesh, "strip"), {}};
  EXPECT_GT(measure_stretch(std::vector<ChartUV>{floater}).gl_mean_e, 10.0);
  OptimizationReport report;
  const ChartUV result = run(*make_scaffold("projected-newton", "green-lagrange"), chart, report);
  EXPECT_TRUE(result.warnings.empty());
  EXPECT_LT(measure_stretch(std::vector<ChartUV>{result}).gl_mean_e, 1e-3);
  EXPECT_LT(report.sweeps, 60);
}

TEST(ProjectedNewton, ReachesLowerEnergyThanTheVertexLocalMovesOnACurvedChart) {
  const Chart chart = wavy_patch_with_filled_hole(24);
  OptimizationReport newton, local;
  const ChartUV a = run(*make_scaffold("projected-newton", "green-lagrange"), chart, newton);
  const ChartUV b = run(*make_scaffold("{name: parallel-newton, max_sweeps: 300}", "green-lagrange"), chart, local);
  EXPECT_TRUE(check_embedding(a.chart, a.uv).ok());
  EXPECT_LE(newton.final_energy, local.final_energy * 1.0001);
  EXPECT_LT(newton.sweeps, local.sweeps);
  // The bound this chart reaches (measured: 0.055); Floater's map is at 3.5.
  EXPECT_LT(measure_stretch(std::vector<ChartUV>{a}).gl_mean_e, 0.08);
}

TEST(ProjectedNewton, SanderGuidedLowersSanderStretchBelowGreenLagrangeGuided) {
  // A spherical cap (everything above z = −0.2 of the unit sphere): no isometric unfolding.
  const Mesh sphere = shapes::icosphere(3);
  std::vector<int> cap;
  for (int f = 0; f < sphere.num_faces(); ++f) {
    double z = 0.0;
    for (int v : sphere.faces[f]) z += sphere.positions[v].z() / 3.0;
    if (z > -0.2) cap.push_back(f);
  }
  const Chart chart = chart_of(extract_submesh(sphere, cap).mesh);
  OptimizationReport report;
  const ChartUV sander = run(*make_scaffold("projected-newton", "sander-l2"), chart, report);
  const ChartUV green = run(*make_scaffold("projected-newton", "green-lagrange"), chart, report);
  const AtlasStretchStats s = measure_stretch(std::vector<ChartUV>{sander});
  const AtlasStretchStats g = measure_stretch(std::vector<ChartUV>{green});
  EXPECT_LT(s.sander_l2, g.sander_l2);
  EXPECT_GT(s.gl_mean_e, g.gl_mean_e);
  // Sander's metric does not fix the size: the chart comes back with its UV area = its 3D area.
  EXPECT_NEAR(s.rho, 1.0, 1e-9);
}

TEST(ProjectedNewton, SupernodalAndSimplicialFactorizationsAgreeForAnyThreadCount) {
  const Chart chart = wavy_patch_with_filled_hole(12);
  auto solve = [&](const std::string& optimizer, int threads) {
    tbb::task_arena arena(threads);
    ChartUV result;
    OptimizationReport report;
    arena.execute([&] { result = run(*make_scaffold(optimizer, "green-lagrange"), chart, report); });
    return std::make_pair(result.uv, report.final_energy);
  };
  // CHOLMOD's OpenMP regions run on the calling thread only while it factors (a per-thread
  // limit that is put back afterwards).
  omp_set_max_active_levels(3);
  const auto one = solve("{name: projected-newton, supernodal_min_unknowns: 0}", 1);
  EXPECT_EQ(omp_get_max_active_levels(), 3);
  const auto two = solve("{name: projected-newton, supernodal_min_unknowns: 0}", 2);
  EXPECT_EQ(one.first, two.first);
  const auto simplicial = solve("projected-newton", 2);
  EXPECT_NEAR(one.second, simplicial.second, 1e-3 * simplicial.second);
}

TEST(ProjectedNewton, VertexStepLimitsStopOnlyTheCornersOfTheTriangleAboutToFlip) {
  // Two separate triangles: the first flips after a tenth of the step (its corner 0 crosses the
  // opposite edge), the second only translates.
  UnfoldingDomain domain;
  domain.uv = {Vec2(0, 1), Vec2(-1, 0), Vec2(1, 0), Vec2(3, 0), Vec2(4, 0), Vec2(3, 1)};
  domain.triangles = {{1, 2, 0}, {3, 4, 5}};
  domain.num_chart_triangles = 2;
  domain.movable.assign(6, 1);
  domain.update_connectivity();
  std::vector<double> direction = {0, -10, 0, 0, 0, 0, 0.5, 0.25, 0.5, 0.25, 0.5, 0.25};
  int bounding = -2;
  EXPECT_NEAR(flip_free_step(domain, direction, &bounding), 0.1, 1e-12);
  EXPECT_EQ(bounding, 0);
  limit_vertex_steps(domain, 0.9, direction);
  EXPECT_NEAR(direction[1], -10 * 0.09, 1e-12);  // 0.9 of the way to its flip
  for (int k = 6; k < 12; ++k) EXPECT_EQ(direction[k], k % 2 == 0 ? 0.5 : 0.25) << k;  // untouched
  EXPECT_GT(flip_free_step(domain, direction), 1.0);
}

TEST(ScaffoldBarrier, IsSmallestAtTheRestShapesAndInfiniteForAFlip) {
  // Two scaffold triangles around a chart triangle; the barrier measures them against their own
  // shapes at the start.
  UnfoldingDomain domain;
  domain.uv = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(1, 1), Vec2(-1, 1)};
  domain.triangles = {{0, 1, 2}, {1, 3, 2}, {0, 2, 4}};
  domain.num_chart_triangles = 1;
  domain.movable.assign(5, 1);
  domain.update_connectivity();
  const std::vector<SurfaceTriangle> rest = scaffold_rest_shapes(domain);
  ASSERT_EQ(rest.size(), 2u);
  const double weight = 0.7;
  EXPECT_NEAR(scaffold_barrier_at_rest(rest, weight), weight * 4.0 * (0.5 + 0.5), 1e-15);
  std::vector<double> gradient(2 * domain.uv.size(), 0.0);
  EXPECT_NEAR(scaffold_barrier(domain, rest, weight, &gradient), scaffold_barrier_at_rest(rest, weight), 1e-12);
  for (double g : gradient) EXPECT_NEAR(g, 0.0, 1e-12);  // a minimum
  domain.uv[3] = Vec2(1.5, 1.2);
  EXPECT_GT(scaffold_barrier(domain, rest, weight), scaffold_barrier_at_rest(rest, weight) + 1e-3);
  domain.uv[3] = Vec2(0.2, 0.2);  // across the edge 1-2
  EXPECT_EQ(scaffold_barrier(domain, rest, weight), std::numeric_limits<double>::infinity());
}

TEST(ScaffoldBarrier, RestShapeOfANearlyStraightStretchKeepsItsHeight) {
  // Three boundary vertices almost on a line (thinness 1e-10, as where a boundary has been
  // straightened): the height √(|e2|² − along²) cancels to 0 there, and a rest shape of zero
  // height would make the barrier +inf at every step.
  UnfoldingDomain domain;
  domain.uv = {Vec2(0, 0), Vec2(0, -1), Vec2(0.004, 0), Vec2(0.0058, 5.8e-13)};
  domain.triangles = {{0, 1, 2}, {0, 2, 3}};
  domain.num_chart_triangles = 1;
  domain.movable.assign(4, 1);
  domain.update_connectivity();
  const std::vector<SurfaceTriangle> rest = scaffold_rest_shapes(domain);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_NEAR(rest[0].area, 0.5 * 0.004 * 5.8e-13, 1e-24);
  EXPECT_NEAR(rest[0].q2.y() * rest[0].q1.x(), 2.0 * rest[0].area, 1e-24);
  const double weight = 0.7;
  EXPECT_NEAR(scaffold_barrier(domain, rest, weight), scaffold_barrier_at_rest(rest, weight), 1e-12);
  domain.uv[3].y() *= 1.5;  // opening it a little costs a finite amount
  EXPECT_TRUE(std::isfinite(scaffold_barrier(domain, rest, weight)));
}

TEST(ProjectedNewton, BadOptionsAreConfigErrors) {
  EXPECT_THROW(make_scaffold("{name: projected-newton, scaffold_weight: -1}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, vertex_step_limits_below: -1}", "green-lagrange"),
               ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, kernel_fraction: 1.5}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, extrapolation_armijo: 0}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, scaffold_stiffness: 1}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, supernodal_ordering: colamd}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, supernode_relaxation: 0.5}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, supernode_relaxation: 5}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, reorder_fill_growth: 0.9}", "green-lagrange"), ConfigError);
  EXPECT_NO_THROW(make_scaffold("{name: projected-newton, supernodal_ordering: amd, supernode_relaxation: 1, "
                                "reorder_fill_growth: 1, supernodal_ordering_min_unknowns: 0}", "green-lagrange"));
  EXPECT_THROW(make_scaffold("{name: projected-newton, supernodal_ordering_min_unknowns: -1}", "green-lagrange"),
               ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, cut_step_retries: -1}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, eigenvalue_filter: flip}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, adaptive_filter_ratio: 1}", "green-lagrange"), ConfigError);
  EXPECT_THROW(make_scaffold("{name: projected-newton, prolongation_arap_iterations: -2}", "green-lagrange"),
               ConfigError);
}

// A square stretched to twice its width, whose optimum (an isometry) is known; each sweep moves the
// map a chosen fraction of the way back, and claims the model's decrease a cut-short step leaves.
struct StretchedSquare {
  UnfoldingDomain domain;
  std::vector<Vec2> isometry;
  StretchedSquare() {
    const Mesh square = shapes::grid(8, 8, 1.0, 1.0);
    std::vector<Vec2> stretched;
    for (const Vec3& p : square.positions) {
      isometry.push_back(p.head<2>());
      stretched.emplace_back(2.0 * p.x(), p.y());
    }
    domain = make_unfolding_domain(chart_of(square), stretched, ScaffoldOptions{.enabled = false}, "square");
  }
  // Sweep k moves the chart vertices fractions[k] of the way to the isometry (the last fraction
  // for the sweeps after).
  std::function<void(int, const UnfoldingObjective&)> sweep(std::vector<double> fractions) {
    return [this, fractions](int k, const UnfoldingObjective&) {
      const double f = fractions[std::min<size_t>(k, fractions.size() - 1)];
      for (int v = 0; v < domain.num_chart_vertices; ++v) domain.uv[v] += f * (isometry[v] - domain.uv[v]);
    };
  }
};

TEST(RunSweeps, AStepCutShortWhileTheModelPromisesMoreDoesNotEndTheRun) {
  const std::unique_ptr<StretchMetric> metric = metric_named("green-lagrange");
  Progress quiet;
  const SweepOptions options{100, 1e-3};
  // The first sweep's step is cut to 1e-6 of the way: the realized decrease alone ends the run
  // there, far from the optimum.
  StretchedSquare plain;
  const double start = UnfoldingObjective(plain.domain, *metric).total();
  const OptimizationReport stopped = run_sweeps(plain.domain, *metric, options, plain.sweep({1e-6, 0.5}), "test", quiet);
  EXPECT_EQ(stopped.sweeps, 1);
  EXPECT_GT(stopped.final_energy, 0.99 * start);
  // With the model's promise (half the energy left) the run goes on to the optimum.
  StretchedSquare cut;
  const UnfoldingObjective objective(cut.domain, *metric);
  const CutStepRule promise{[&] { return 0.5 * objective.total(); }, 3};
  const OptimizationReport finished =
      run_sweeps(cut.domain, *metric, options, cut.sweep({1e-6, 0.5}), "test", quiet, NAN, promise);
  EXPECT_GT(finished.sweeps, 5);
  EXPECT_LT(finished.final_energy, 1e-4 * start);
  // A promise that never comes true ends the run after `retries` more sweeps.
  StretchedSquare stuck;
  const UnfoldingObjective stuck_objective(stuck.domain, *metric);
  const CutStepRule empty_promise{[&] { return 0.5 * stuck_objective.total(); }, 3};
  const OptimizationReport gave_up =
      run_sweeps(stuck.domain, *metric, options, stuck.sweep({1e-6}), "test", quiet, NAN, empty_promise);
  EXPECT_EQ(gave_up.sweeps, 1 + empty_promise.retries);
  // A promise below the tolerance changes nothing.
  StretchedSquare small;
  const UnfoldingObjective small_objective(small.domain, *metric);
  const CutStepRule small_promise{[&] { return 1e-4 * small_objective.total(); }, 3};
  EXPECT_EQ(run_sweeps(small.domain, *metric, options, small.sweep({1e-6, 0.5}), "test", quiet, NAN, small_promise)
                .sweeps,
            1);
}

// An optimizer that fails in a chosen way, for the parameterizer's fallback.
class BrokenOptimizer : public Optimizer {
 public:
  explicit BrokenOptimizer(bool throws) : throws_(throws) {}
  std::string name() const override { return "broken"; }
  OptimizationReport optimize(UnfoldingDomain& domain, const StretchMetric&, std::uint64_t, Progress&) const override {
    if (throws_) throw SolverError("chart '" + domain.chart_name + "': the solve diverged");
    // Mirror the chart: every triangle flips.
    for (int v = 0; v < domain.num_chart_vertices; ++v) domain.uv[v].x() = -domain.uv[v].x();
    return {};
  }

 private:
  bool throws_;
};

TEST(ScaffoldParameterizer, AFailedOptimizationKeepsTheInitialMapWithAWarning) {
  const Chart chart = wavy_patch_with_filled_hole(10);
  const std::vector<Vec2> initial = floater_parameterization(chart.mesh, "chart 7");
  for (bool throws : {true, false}) {
    const ScaffoldParameterizer parameterizer({}, metric_named("green-lagrange"), std::make_unique<BrokenOptimizer>(throws));
    Progress progress;
    const ChartUV result = parameterizer.parameterize(chart, "chart 7", 1, progress);
    EXPECT_EQ(result.uv, initial);
    ASSERT_EQ(result.warnings.size(), 1u);
    EXPECT_NE(result.warnings[0].find("chart 7"), std::string::npos);
    EXPECT_NE(result.warnings[0].find("kept the initial floater map"), std::string::npos);
    EXPECT_NE(result.warnings[0].find(throws ? "diverged" : "optimizer 'broken'"), std::string::npos)
        << result.warnings[0];
  }
}

// The chart's own triangles, its filler's left out (UnfoldingDomain::num_chart_triangles).
double input_faces(const Chart& chart) {
  return static_cast<double>(std::count_if(chart.face_source.begin(), chart.face_source.end(), [](int f) { return f >= 0; }));
}

TEST(ScaffoldParameterizer, BegunAndFinishedItGivesWhatParameterizeGives) {
  const Chart chart = wavy_patch_with_filled_hole(24);
  const std::unique_ptr<Parameterizer> parameterizer = make_scaffold("projected-newton", "green-lagrange");
  Progress progress;
  const std::unique_ptr<PendingChart> pending = parameterizer->begin(chart, "chart 7", 3, progress);
  // Below the coarse-to-fine size: its iterations are not capped.
  EXPECT_EQ(pending->expected_cost(), 30.0 * input_faces(chart));
  const ChartUV two_steps = pending->finish(progress);
  const ChartUV whole = parameterizer->parameterize(chart, "chart 7", 3, progress);
  EXPECT_EQ(two_steps.uv, whole.uv);
  EXPECT_EQ(two_steps.unfolding, whole.unfolding);
  EXPECT_TRUE(two_steps.warnings.empty());
}

TEST(ScaffoldParameterizer, BegunAndFinishedAFailedOptimizationKeepsTheInitialMap) {
  const Chart chart = wavy_patch_with_filled_hole(10);
  const ScaffoldParameterizer parameterizer({}, metric_named("green-lagrange"), std::make_unique<BrokenOptimizer>(true));
  Progress progress;
  const std::unique_ptr<PendingChart> pending = parameterizer.begin(chart, "chart 7", 1, progress);
  // The default start (Optimizer::begin) does nothing, and counts the chart's triangles.
  EXPECT_EQ(pending->expected_cost(), input_faces(chart));
  const ChartUV result = pending->finish(progress);
  EXPECT_EQ(result.uv, floater_parameterization(chart.mesh, "chart 7"));
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_NE(result.warnings[0].find("diverged"), std::string::npos);
}

}  // namespace
}  // namespace fa
