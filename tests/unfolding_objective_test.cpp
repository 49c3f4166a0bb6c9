#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <tbb/global_control.h>

#include "metrics/register.hpp"
#include "solvers/unfold/floater.hpp"
#include "solvers/unfold/unfolding_objective.hpp"
#include "tests/unfolding_fixtures.hpp"

namespace fa {
namespace {

std::unique_ptr<StretchMetric> make_metric(const std::string& name) {
  register_metrics();
  return StretchMetricRegistry::instance().create(YAML::Node(name), "metric");
}

const char* const kScalableMetrics[] = {"green-lagrange", "sander-l2", "sander-linf", "symmetric-dirichlet"};

TEST(ScaleTerms, GiveTheDensityOfTheScaledMap) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> entry(-2.0, 2.0);
  for (const char* name : kScalableMetrics) {
    const auto metric = make_metric(name);
    for (int trial = 0; trial < 20; ++trial) {
      Matrix2 j;
      j << entry(rng), entry(rng), entry(rng), entry(rng);
      if (j.determinant() < 0.1) j.col(0) *= -1.0;
      for (double r : {0.3, 1.0, 2.7}) {
        const double expected = metric->density(std::sqrt(r) * j, nullptr);
        EXPECT_NEAR(scaled_density(*metric->scale_terms(j), r), expected, 1e-9 * (1.0 + expected)) << name;
      }
    }
  }
  EXPECT_FALSE(make_metric("sorkine")->scale_terms(Matrix2::Identity()));
}

TEST(RobustOrientation, ThinTrianglesThatPassSurviveRounding) {
  // Triangles at angles from 1e-16 to 1e-4, sides from 1e-3 to 1e3, up to 5 from the origin:
  // those that pass stay counter-clockwise under uniform scales and shifts in double precision
  // (as the scale to the 3D area and the packer apply); only nearly flat ones fail.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int passed = 0, rejected = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double angle = std::pow(10.0, -16.0 + 12.0 * unit(rng)), length = std::pow(10.0, -3.0 + 6.0 * unit(rng));
    const Vec2 origin(unit(rng) * 10.0 - 5.0, unit(rng) * 10.0 - 5.0), along(std::cos(trial), std::sin(trial));
    const Vec2 across(-along.y(), along.x());
    const UVTriangle uv = {origin, origin + length * along,
                           origin + 0.5 * length * along + angle * 0.5 * length * across};
    if (!is_robustly_oriented(uv)) {
      ++rejected;
      EXPECT_LT(angle, 1e-6);
      continue;
    }
    ++passed;
    for (int k = 0; k < 5; ++k) {
      const double factor = std::pow(10.0, -2.0 + 4.0 * unit(rng));
      const Vec2 shift(unit(rng), unit(rng));
      const UVTriangle moved = {factor * uv[0] + shift, factor * uv[1] + shift, factor * uv[2] + shift};
      EXPECT_TRUE(is_well_oriented(moved)) << angle << " " << factor;
    }
  }
  EXPECT_GT(passed, 1000);
  EXPECT_GT(rejected, 500);
}

// A real optimization problem: the curved patch with its filled hole, Floater's map, the scaffold.
UnfoldingDomain wavy_domain(UnfoldingScale scale) {
  const Chart chart = fixtures::wavy_patch_with_filled_hole(10);
  UnfoldingDomain domain =
      make_unfolding_domain(chart, floater_parameterization(chart.mesh, "wavy"), ScaffoldOptions{}, "wavy");
  domain.scale = scale;
  // Off the circle, so that boundary vertices have non-zero gradients of every kind.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);
  for (int v = 0; v < domain.num_chart_vertices; ++v) domain.uv[v] += Vec2(jitter(rng), jitter(rng));
  EXPECT_TRUE(domain_is_embedded(domain));
  return domain;
}

TEST(UnfoldingObjective, AtTheSurfaceAreaItDoesNotDependOnTheLayoutsSize) {
  for (const char* name : kScalableMetrics) {
    const auto metric = make_metric(name);
    UnfoldingDomain domain = wavy_domain(UnfoldingScale::SurfaceArea);
    const UnfoldingObjective objective(domain, *metric);
    const double before = objective.total();
    for (Vec2& p : domain.uv) p *= 3.7;
    EXPECT_NEAR(objective.total(), before, 1e-9 * before) << name;
  }
  // At the absolute scale Green-Lagrange has a size of its own.
  const auto gl = make_metric("green-lagrange");
  UnfoldingDomain domain = wavy_domain(UnfoldingScale::Absolute);
  const UnfoldingObjective objective(domain, *gl);
  const double before = objective.total();
  for (Vec2& p : domain.uv) p *= 3.7;
  EXPECT_GT(std::abs(objective.total() - before), 0.1 * before);
}

TEST(UnfoldingObjective, GradientsMatchFiniteDifferencesAndMovesAreExact) {
  for (const UnfoldingScale scale : {UnfoldingScale::SurfaceArea, UnfoldingScale::Absolute})
    for (const char* name : {"green-lagrange", "sander-l2", "symmetric-dirichlet", "conformal-mips", "area-distortion"}) {
      const auto metric = make_metric(name);
      if (scale == UnfoldingScale::Absolute && metric->needs_global_scale()) continue;
      UnfoldingDomain domain = wavy_domain(scale);
      const UnfoldingObjective objective(domain, *metric);
      std::vector<double> gradient;
      const double energy = objective.gradient(gradient);
      EXPECT_NEAR(energy, objective.total(), 1e-12 * energy);
      const UnfoldingObjective::Sums global = objective.sums();
      // Vertex 0 is on the chart's boundary (Floater's circle), the middle one inside.
      for (int v : {0, domain.num_chart_vertices / 2}) {
        const UnfoldingObjective::Sums here = objective.local(v, domain.uv[v]);
        const Vec2 local = objective.local_gradient(v, global, here, domain.uv[v]);
        for (int axis = 0; axis < 2; ++axis) {
          const double h = 1e-6;
          const Vec2 start = domain.uv[v];
          domain.uv[v][axis] = start[axis] + h;
          const double up = objective.total();
          domain.uv[v][axis] = start[axis] - h;
          const double down = objective.total();
          domain.uv[v] = start;
          const double numeric = (up - down) / (2.0 * h);
          const double tolerance = 1e-5 * (std::abs(numeric) + 1e-3 * energy);
          EXPECT_NEAR(gradient[2 * v + axis], numeric, tolerance) << name << " vertex " << v;
          EXPECT_NEAR(local[axis], numeric, tolerance) << name << " vertex " << v;
        }
        // The one-ring predicts the whole objective after a move exactly.
        const Vec2 target = domain.uv[v] + Vec2(1e-3, -5e-4);
        const double predicted = objective.moved_value(global, here, objective.local(v, target));
        // And its gradient there, from the sums before the move, is the whole objective's.
        const Vec2 local_there = objective.local_gradient(v, global, here, target);
        const Vec2 start = domain.uv[v];
        domain.uv[v] = target;
        EXPECT_NEAR(predicted, objective.total(), 1e-10 * energy) << name;
        std::vector<double> moved_gradient;
        objective.gradient(moved_gradient);
        for (int axis = 0; axis < 2; ++axis)
          EXPECT_NEAR(local_there[axis], moved_gradient[2 * v + axis],
                      1e-8 * (std::abs(moved_gradient[2 * v + axis]) + energy))
              << name << " vertex " << v;
        domain.uv[v] = start;
      }
    }
}

// Where every residual is zero (the flat square at its own shape, at whatever size it is laid
// out), Gauss-Newton is the exact Hessian, so at the surface-area scale it must carry λ² as the
// finite differences do; elsewhere its model is PSD and the gradient is the exact one.
TEST(UnfoldingObjective, TheGaussNewtonModelIsTheExactHessianWhereTheResidualsVanish) {
  const auto gl = fixtures::green_lagrange();
  UnfoldingDomain domain = fixtures::unit_square_to_itself();
  domain.scale = UnfoldingScale::SurfaceArea;
  for (Vec2& p : domain.uv) p *= 2.5;  // λ = 0.4
  const UnfoldingObjective objective(domain, *gl);
  const int centre = fixtures::centre_of_square(domain);
  ASSERT_GE(centre, 0);
  const UnfoldingObjective::Sums global = objective.sums();
  const UnfoldingObjective::Sums here = objective.local(centre, domain.uv[centre]);
  Vec2 exact_gradient, gn_gradient;
  Matrix2 exact, gauss_newton;
  objective.local_derivatives(centre, global, here, exact_gradient, exact, false);
  objective.local_derivatives(centre, global, here, gn_gradient, gauss_newton, true);
  ASSERT_GT(exact.norm(), 0.0);
  EXPECT_LT((gauss_newton - exact).norm(), 1e-6 * exact.norm()) << gauss_newton << "\n" << exact;

  domain.uv[centre] += Vec2(0.04, -0.03);  // strained: the residuals' curvature is left out
  const UnfoldingObjective::Sums moved_global = objective.sums();
  const UnfoldingObjective::Sums moved_here = objective.local(centre, domain.uv[centre]);
  objective.local_derivatives(centre, moved_global, moved_here, exact_gradient, exact, false);
  objective.local_derivatives(centre, moved_global, moved_here, gn_gradient, gauss_newton, true);
  EXPECT_GT((gauss_newton - exact).norm(), 1e-3 * exact.norm());
  EXPECT_EQ(gn_gradient, objective.local_gradient(centre, moved_global, moved_here, domain.uv[centre]));
  EXPECT_EQ(gauss_newton(0, 1), gauss_newton(1, 0));
  const Eigen::SelfAdjointEigenSolver<Matrix2> eigen(gauss_newton);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
}

// From 2048 triangles sums() and gradient() measure the triangles in parallel and add them up in
// triangle order: bit for bit the serial loop's sums, for any number of threads.
TEST(UnfoldingObjective, ALargeDomainsSumsAndGradientAreTheSerialLoopsOnAnyThreadCount) {
  const auto metric = make_metric("green-lagrange");
  const Chart chart = fixtures::wavy_patch_with_filled_hole(50);
  UnfoldingDomain domain =
      make_unfolding_domain(chart, floater_parameterization(chart.mesh, "wavy"), ScaffoldOptions{}, "wavy");
  domain.scale = UnfoldingScale::SurfaceArea;
  ASSERT_GE(domain.num_chart_triangles, 2048);
  const UnfoldingObjective objective(domain, *metric);

  UnfoldingObjective::Sums serial;
  for (int t = 0; t < domain.num_chart_triangles; ++t) {
    const UVTriangle uv = uv_triangle(domain, t);
    serial.uv_area += signed_area(uv);
    const ScaleTerms terms = *metric->scale_terms(surface_jacobian(domain.surface[t], uv));
    for (int k = 0; k < 4; ++k) serial.terms[k] += domain.surface[t].area * terms[k];
  }
  const double factor = objective.uv_scale(serial), d_area = objective.area_derivative(serial);
  std::vector<double> serial_gradient(2 * domain.uv.size(), 0.0);
  for (int t = 0; t < domain.num_chart_triangles; ++t) {
    const Face& f = domain.triangles[t];
    UVTriangle uv = uv_triangle(domain, t), at_scale = uv;
    for (Vec2& p : at_scale) p *= factor;
    Vector6 g;
    metric->energy(domain.surface[t], at_scale, g);
    g *= domain.surface[t].area * factor;
    for (int k = 0; k < 3; ++k) {
      const Vec2 w = uv[(k + 1) % 3] - uv[(k + 2) % 3];
      const Vec2 total = g.segment<2>(2 * k) + Vec2(d_area * 0.5 * Vec2(w.y(), -w.x()));
      serial_gradient[2 * f[k]] += total.x();
      serial_gradient[2 * f[k] + 1] += total.y();
    }
  }
  for (size_t v = 0; v < domain.uv.size(); ++v)
    if (!domain.movable[v]) serial_gradient[2 * v] = serial_gradient[2 * v + 1] = 0.0;

  for (int threads : {1, 2}) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const UnfoldingObjective::Sums sums = objective.sums();
    EXPECT_TRUE(sums.terms == serial.terms) << threads;
    EXPECT_EQ(sums.uv_area, serial.uv_area) << threads;
    std::vector<double> gradient;
    EXPECT_EQ(objective.gradient(gradient), objective.value(serial)) << threads;
    EXPECT_TRUE(gradient == serial_gradient) << threads;
  }
  // One scaffold triangle flipped: the whole objective is infinite, as in the serial loop.
  const Face& last = domain.triangles.back();
  std::swap(domain.uv[last[1]], domain.uv[last[2]]);
  EXPECT_FALSE(std::isfinite(objective.total()));
}

}  // namespace
}  // namespace fa
