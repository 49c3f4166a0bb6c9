#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/shapes.hpp"
#include "metrics/atlas_stats.hpp"
#include "metrics/green_lagrange.hpp"
#include "metrics/register.hpp"
#include "metrics/stretch_metric.hpp"

namespace fa {
namespace {

const std::vector<std::string> kMetrics = {"green-lagrange",      "sander-l2",      "sander-linf",
                                           "sorkine",             "symmetric-dirichlet",
                                           "conformal-mips",      "area-distortion", "exp-symmetric-dirichlet",
                                           "arap"};

std::unique_ptr<StretchMetric> make_metric(const std::string& name) {
  register_metrics();
  return StretchMetricRegistry::instance().create(YAML::Node(name), "metric");
}

// A random 3D triangle and a random counter-clockwise UV triangle of comparable size.
struct RandomPair {
  SurfaceTriangle surface;
  UVTriangle uv;
};
RandomPair random_pair(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  RandomPair pair;
  for (;;) {
    const Vec3 p0(coord(rng), coord(rng), coord(rng)), p1(coord(rng), coord(rng), coord(rng)),
        p2(coord(rng), coord(rng), coord(rng));
    pair.surface = flatten_triangle(p0, p1, p2);
    for (Vec2& u : pair.uv) u = Vec2(coord(rng), coord(rng));
    if (signed_area(pair.uv) < 0) std::swap(pair.uv[1], pair.uv[2]);
    if (pair.surface.area > 0.05 && signed_area(pair.uv) > 0.05) return pair;
  }
}

UVTriangle transformed(const UVTriangle& uv, const Matrix2& m, const Vec2& shift) {
  UVTriangle out;
  for (int k = 0; k < 3; ++k) out[k] = m * uv[k] + shift;
  return out;
}

TEST(StretchMetric, FlattenedTriangleKeepsLengthsAndArea) {
  const Vec3 p0(0.3, -1.0, 2.0), p1(1.0, 0.5, 0.0), p2(-0.5, 0.2, 1.0);
  const SurfaceTriangle t = flatten_triangle(p0, p1, p2);
  EXPECT_NEAR(t.q1.norm(), (p1 - p0).norm(), 1e-12);
  EXPECT_NEAR(t.q2.norm(), (p2 - p0).norm(), 1e-12);
  EXPECT_NEAR((t.q2 - t.q1).norm(), (p2 - p1).norm(), 1e-12);
  EXPECT_NEAR(t.area, 0.5 * (p1 - p0).cross(p2 - p0).norm(), 1e-12);
  EXPECT_NEAR(signed_area({Vec2::Zero(), t.q1, t.q2}), t.area, 1e-12);
}

TEST(StretchMetric, FlattenedSliverKeepsItsArea) {
  // A sliver 1e-10 high over an edge of length ~2, tilted in 3D: the height from
  // √(|e2|² − along²) cancels to 0 there (or to a multiple of 1e-8), the flattened triangle must
  // keep the area of the 3D one to its own precision.
  const Vec3 p0(0.3, -1.0, 2.0), direction = Vec3(1.0, 0.5, -0.7).normalized();
  const Vec3 up = direction.cross(Vec3(0.0, 0.0, 1.0)).normalized();
  for (double height : {1e-6, 1e-9, 1e-10, 1e-12}) {
    const Vec3 p1 = p0 + 2.0 * direction, p2 = p0 + 1.3 * direction + height * up;
    const SurfaceTriangle t = flatten_triangle(p0, p1, p2);
    const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    EXPECT_GT(t.q2.y(), 0.0) << height;
    EXPECT_NEAR(signed_area({Vec2::Zero(), t.q1, t.q2}) / area, 1.0, 1e-6) << height;
    EXPECT_NEAR(t.area / area, 1.0, 1e-12) << height;
  }
}

TEST(StretchMetric, ThinnessIsHeightOverTheLongestEdge) {
  // Longest edge from corner 2 to corner 0 (length 4); the apex at height 0.5 above it.
  const UVTriangle thin{Vec2(4.0, 0.0), Vec2(1.0, 0.5), Vec2(0.0, 0.0)};
  EXPECT_EQ(longest_edge(thin), 2);
  EXPECT_NEAR(thinness(thin), 0.5 / 4.0, 1e-15);
  const UVTriangle flipped{thin[0], thin[2], thin[1]};
  EXPECT_NEAR(thinness(flipped), -0.5 / 4.0, 1e-15);
  const UVTriangle equilateral{Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(0.5, std::sqrt(3.0) / 2.0)};
  EXPECT_NEAR(thinness(equilateral), std::sqrt(3.0) / 2.0, 1e-15);
  // Invariant to rotating, moving and scaling the triangle.
  const Eigen::Rotation2Dd rotation(0.7);
  const UVTriangle moved{2.5 * (rotation * thin[0]) + Vec2(3, -1), 2.5 * (rotation * thin[1]) + Vec2(3, -1),
                         2.5 * (rotation * thin[2]) + Vec2(3, -1)};
  EXPECT_NEAR(thinness(moved), thinness(thin), 1e-14);
  EXPECT_EQ(thinness({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}), 0.0);
}

TEST(StretchMetric, GradientsMatchFiniteDifferences) {
  std::mt19937_64 rng(7);
  for (const std::string& name : kMetrics) {
    const auto metric = make_metric(name);
    for (int trial = 0; trial < 50; ++trial) {
      const RandomPair pair = random_pair(rng);
      Vector6 gradient;
      const double value = metric->energy(pair.surface, pair.uv, gradient);
      EXPECT_NEAR(value, metric->energy(pair.surface, pair.uv), 1e-12 * std::max(1.0, std::abs(value)));
      for (int i = 0; i < 6; ++i) {
        const double h = 1e-6;
        UVTriangle plus = pair.uv, minus = pair.uv;
        plus[i / 2][i % 2] += h;
        minus[i / 2][i % 2] -= h;
        const double fd = (metric->energy(pair.surface, plus) - metric->energy(pair.surface, minus)) / (2 * h);
        EXPECT_NEAR(gradient[i], fd, 1e-5 * std::max(1.0, std::abs(fd))) << name << " trial " << trial << " i " << i;
      }
    }
  }
}

TEST(StretchMetric, GreenLagrangeResidualsAreItsSquaresWithExactJacobian) {
  const auto metric = make_metric("green-lagrange");
  ASSERT_TRUE(metric->is_sum_of_squares());
  ASSERT_EQ(metric->num_residuals(), 3);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const RandomPair pair = random_pair(rng);
    double r[3], jac[18];
    metric->residuals(pair.surface, pair.uv, r, jac);
    EXPECT_NEAR(r[0] * r[0] + r[1] * r[1] + r[2] * r[2], metric->energy(pair.surface, pair.uv), 1e-9);
    for (int i = 0; i < 6; ++i) {
      const double h = 1e-6;
      UVTriangle plus = pair.uv, minus = pair.uv;
      plus[i / 2][i % 2] += h;
      minus[i / 2][i % 2] -= h;
      double rp[3], rm[3];
      metric->residuals(pair.surface, plus, rp, nullptr);
      metric->residuals(pair.surface, minus, rm, nullptr);
      for (int k = 0; k < 3; ++k) {
        const double fd = (rp[k] - rm[k]) / (2 * h);
        EXPECT_NEAR(jac[6 * k + i], fd, 1e-5 * std::max(1.0, std::abs(fd)));
      }
    }
  }
}

TEST(StretchMetric, IsometryHasTheIdealValues) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomPair pair = random_pair(rng);
    // The UV triangle congruent to the 3D one, rotated and moved.
    const double angle = 0.37 * trial;
    const Matrix2 rotation = Eigen::Rotation2Dd(angle).toRotationMatrix();
    const UVTriangle uv = transformed({Vec2::Zero(), pair.surface.q1, pair.surface.q2}, rotation, Vec2(2.0, -1.0));
    auto figure = [&](const std::string& name) {
      const auto m = make_metric(name);
      return m->figure(m->energy(pair.surface, uv));
    };
    EXPECT_NEAR(figure("green-lagrange"), 0.0, 1e-6);
    EXPECT_NEAR(figure("sander-l2"), 1.0, 1e-9);
    EXPECT_NEAR(figure("sander-linf"), 1.0, 1e-9);
    EXPECT_NEAR(figure("sorkine"), 1.0, 1e-9);
    EXPECT_NEAR(figure("symmetric-dirichlet"), 4.0, 1e-9);
    EXPECT_NEAR(figure("conformal-mips"), 2.0, 1e-9);
    EXPECT_NEAR(figure("area-distortion"), 2.0, 1e-9);
    EXPECT_NEAR(figure("exp-symmetric-dirichlet"), 1.0, 1e-9);
    EXPECT_NEAR(figure("arap"), 0.0, 1e-9);
  }
}

// ARAP is (σ_max − 1)² + (σ_min − 1)² against the nearest rotation, also where J is rotated.
TEST(StretchMetric, ArapIsTheDistanceToTheNearestRotation) {
  const auto arap = make_metric("arap");
  const Matrix2 rotation = Eigen::Rotation2Dd(0.9).toRotationMatrix();
  const Matrix2 stretch = (Matrix2() << 2.0, 0.0, 0.0, 0.5).finished();
  EXPECT_NEAR(arap->density(rotation * stretch, nullptr), 1.0 + 0.25, 1e-12);
  EXPECT_NEAR(arap->density(3.0 * rotation, nullptr), 2.0 * 4.0, 1e-12);
  // Finite where the map collapses or flips: a collapse to a segment is (2 − 1)² + (0 − 1)².
  EXPECT_NEAR(arap->density((Matrix2() << 2.0, 0.0, 0.0, 0.0).finished(), nullptr), 2.0, 1e-12);
  EXPECT_TRUE(std::isfinite(arap->density((Matrix2() << 1.0, 0.0, 0.0, -1.0).finished(), nullptr)));
  EXPECT_FALSE(arap->scale_terms(stretch));
}

// Each of the two sees one half of the distortion: MIPS the angles, area distortion the area; the
// exponential symmetric Dirichlet is its exponent.
TEST(StretchMetric, ConformalMipsAreaDistortionAndExponentialSymmetricDirichlet) {
  const auto mips = make_metric("conformal-mips");
  const auto area = make_metric("area-distortion");
  const Matrix2 similarity = 1.7 * Eigen::Rotation2Dd(0.4).toRotationMatrix();
  EXPECT_NEAR(mips->density(similarity, nullptr), 2.0, 1e-12);
  EXPECT_NEAR(area->density(similarity, nullptr), 1.7 * 1.7 + 1.0 / (1.7 * 1.7), 1e-12);
  const Matrix2 shear_keeping_area = (Matrix2() << 2.0, 0.0, 0.0, 0.5).finished();
  EXPECT_NEAR(area->density(shear_keeping_area, nullptr), 2.0, 1e-12);
  EXPECT_NEAR(mips->density(shear_keeping_area, nullptr), 2.0 / 0.5 + 0.5 / 2.0, 1e-12);
  const Matrix2 flipped = (Matrix2() << 1.0, 0.0, 0.0, -1.0).finished();
  EXPECT_TRUE(std::isinf(mips->density(flipped, nullptr)));
  EXPECT_TRUE(std::isinf(area->density(flipped, nullptr)));
  // exp(s (SD - 4)) with the option s: e at a symmetric Dirichlet of 4 + 1/s.
  register_metrics();
  const auto exp_sd = StretchMetricRegistry::instance().create(YAML::Load("{name: exp-symmetric-dirichlet, s: 0.5}"), "metric");
  const auto sd = make_metric("symmetric-dirichlet");
  EXPECT_NEAR(exp_sd->density(shear_keeping_area, nullptr),
              std::exp(0.5 * (sd->density(shear_keeping_area, nullptr) - 4.0)), 1e-12);
  EXPECT_FALSE(exp_sd->scale_terms(shear_keeping_area));
  EXPECT_THROW(StretchMetricRegistry::instance().create(YAML::Load("{name: exp-symmetric-dirichlet, s: 0}"), "metric"),
               ConfigError);
  // The scale terms give the density of the scaled map: J·sqrt(r) for r = 2.5.
  const Matrix2 j = (Matrix2() << 1.2, 0.3, -0.2, 0.7).finished();
  for (const auto* metric : {mips.get(), area.get()})
    EXPECT_NEAR(scaled_density(*metric->scale_terms(j), 2.5), metric->density(std::sqrt(2.5) * j, nullptr), 1e-12)
        << metric->name();
}

TEST(StretchMetric, TensorsOfEquation18ShareSanderButNotGreenLagrange) {
  // UV → surface maps J with JᵀJ equal to the three tensors G of eq. 18.
  const Matrix2 tensors[3] = {(Matrix2() << 1, 0, 0, 1).finished(), (Matrix2() << 0.5, 0, 0, 1.5).finished(),
                              (Matrix2() << 1, 0.5, 0.5, 1).finished()};
  const auto sander = make_metric("sander-l2");
  const auto gl = make_metric("green-lagrange");
  double gl_values[3];
  for (int i = 0; i < 3; ++i) {
    const Matrix2 j = Eigen::LLT<Matrix2>(tensors[i]).matrixU();  // JᵀJ = G
    ASSERT_TRUE((j.transpose() * j - tensors[i]).norm() < 1e-12);
    EXPECT_NEAR(sander->figure(sander->density(j, nullptr)), 1.0, 1e-12);
    gl_values[i] = gl->density(j, nullptr);
    // Through the triangle path too: a UV triangle that J maps onto a surface triangle.
    const SurfaceTriangle surface = flatten_triangle(Vec3::Zero(), Vec3(1, 0, 0), Vec3(0.3, 0.8, 0));
    const Matrix2 inverse = j.inverse();
    const UVTriangle uv = {Vec2::Zero(), inverse * surface.q1, inverse * surface.q2};
    EXPECT_NEAR(gl->energy(surface, uv), gl_values[i], 1e-9);
  }
  EXPECT_NEAR(gl_values[0], 0.0, 1e-12);
  EXPECT_NEAR(gl_values[1], 2 * (0.25 + 0.25), 1e-12);  // 2((a−1)² + 2b² + (c−1)²)
  EXPECT_NEAR(gl_values[2], 2 * (2 * 0.25), 1e-12);
  EXPECT_GT(gl_values[1], gl_values[0]);
  EXPECT_GT(gl_values[2], gl_values[0]);
  // The conformal and area halves add up to the whole (eq. 19).
  for (const Matrix2& g : tensors) {
    const Matrix2 j = Eigen::LLT<Matrix2>(g).matrixU();
    EXPECT_NEAR(GreenLagrangeMetric::conformal_part(j) + GreenLagrangeMetric::area_part(j), gl->density(j, nullptr),
                1e-12);
  }
}

TEST(StretchMetric, InvariantToRotatingAndMovingTheUVTriangle) {
  std::mt19937_64 rng(5);
  for (const std::string& name : kMetrics) {
    const auto metric = make_metric(name);
    for (int trial = 0; trial < 20; ++trial) {
      const RandomPair pair = random_pair(rng);
      const Matrix2 rotation = Eigen::Rotation2Dd(0.9 * trial + 0.1).toRotationMatrix();
      const double a = metric->energy(pair.surface, pair.uv);
      const double b = metric->energy(pair.surface, transformed(pair.uv, rotation, Vec2(0.5, 3.0)));
      EXPECT_NEAR(a, b, 1e-9 * std::max(1.0, std::abs(a))) << name;
    }
  }
}

TEST(AtlasStats, ScaleIsFactoredOutAndFlipsAreCounted) {
  // A flat grid mapped by its own (x, y) scaled by 3: ρ = 1/3 and every figure is ideal.
  const Mesh grid = shapes::grid(6, 4, 1.5, 1.0);
  ChartUV chart;
  chart.chart.mesh = grid;
  chart.chart.vertex_source.assign(grid.num_vertices(), 0);
  chart.chart.face_source.assign(grid.num_faces(), 0);
  for (const Vec3& p : grid.positions) chart.uv.emplace_back(3.0 * p.x(), 3.0 * p.y());
  AtlasStretchStats stats = measure_stretch(std::vector<ChartUV>{chart});
  EXPECT_NEAR(stats.rho, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(stats.gl_mean_e, 0.0, 1e-9);
  EXPECT_NEAR(stats.sander_l2, 1.0, 1e-12);
  EXPECT_EQ(stats.flipped, 0);
  EXPECT_EQ(stats.degenerate, 0);
  EXPECT_EQ(stats.triangles, grid.num_faces());
  ASSERT_EQ(stats.metrics.size(), 5u);
  EXPECT_NEAR(stats.metrics[3].max, 1.0, 1e-9);  // sorkine
  // Stretch along x by 2: a = 4·(ρ-corrected) ... compare with the closed form.
  for (Vec2& u : chart.uv) u.x() *= 2.0;
  stats = measure_stretch(std::vector<ChartUV>{chart});
  // UV = diag(6, 3)·p, ρ = 1/sqrt(18): P_s = 1/(6ρ), P_t = 1/(3ρ), a = 18/36 = 0.5, c = 18/9 = 2.
  EXPECT_NEAR(stats.sander_l2, std::sqrt((0.5 + 2.0) / 2), 1e-12);
  EXPECT_NEAR(stats.gl_mean_e, std::sqrt(2 * (0.25 + 1.0)), 1e-12);
  EXPECT_NEAR(stats.gl_conformal_mean, 1.5, 1e-12);
  EXPECT_NEAR(stats.gl_area_mean, 0.5, 1e-12);
  // One flipped and one collapsed triangle.
  const Face first = chart.chart.mesh.faces[0];
  chart.chart.mesh.faces.push_back({first[0], first[2], first[1]});
  chart.chart.face_source.push_back(0);
  chart.chart.mesh.faces.push_back({0, 1, 1});
  chart.chart.face_source.push_back(0);
  stats = measure_stretch(std::vector<ChartUV>{chart});
  EXPECT_EQ(stats.flipped, 1);
  EXPECT_EQ(stats.degenerate, 1);
  const nlohmann::json json = stats.to_json();
  EXPECT_EQ(json["flipped"], 1);
  EXPECT_TRUE(json["metrics"].contains("green-lagrange"));
}

// p95 against its definition, over random triangles (some repeated, so figures tie): the area of
// the smaller figures is below 95 % of the total, that of the figures up to it at least 95 %.
TEST(AtlasStats, ThePercentileIsTheSmallestFigureBelowWhichTheShareOfTheAreaLies) {
  std::mt19937_64 rng(7);
  std::vector<StretchSample> samples;
  for (int i = 0; i < 5000; ++i) {
    const RandomPair pair = random_pair(rng);
    samples.push_back({pair.surface, pair.uv, 0});
    if (i % 10 == 0) samples.push_back(samples.back());
  }
  const AtlasStretchStats stats = measure_stretch(samples);
  ASSERT_EQ(stats.metrics.size(), 5u);
  for (const MetricStats& m : stats.metrics) {
    const auto metric = make_metric(m.metric);
    std::vector<double> figures;
    double total = 0.0, below = 0.0, up_to = 0.0;
    for (const StretchSample& sample : samples) {
      UVTriangle scaled = sample.uv;
      for (Vec2& p : scaled) p *= stats.rho;
      figures.push_back(metric->figure(metric->density(surface_jacobian(sample.surface, scaled), nullptr)));
      total += sample.surface.area;
    }
    for (size_t i = 0; i < samples.size(); ++i) {
      if (figures[i] < m.p95) below += samples[i].surface.area;
      if (figures[i] <= m.p95) up_to += samples[i].surface.area;
    }
    EXPECT_NE(std::find(figures.begin(), figures.end(), m.p95), figures.end()) << m.metric;
    EXPECT_LT(below, 0.95 * total) << m.metric;
    EXPECT_GE(up_to, 0.95 * total * (1.0 - 1e-12)) << m.metric;
    EXPECT_LT(m.p95, m.max) << m.metric;
  }
}

}  // namespace
}  // namespace fa
