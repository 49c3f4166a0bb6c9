#include "solvers/projected_newton.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"

namespace fa {

void ProjectedNewtonOptions::read(OptionReader& options) {
  sweeps.read(options);
  options.read("scaffold_stiffness", scaffold_stiffness);
  options.read("kernel_fraction", kernel_fraction);
  options.read("backtracking_steps", backtracking_steps);
  if (!(scaffold_stiffness >= 0.0)) throw ConfigError(options.where() + ": scaffold_stiffness must be >= 0");
  if (!(kernel_fraction > 0.0 && kernel_fraction < 1.0))
    throw ConfigError(options.where() + ": kernel_fraction must be in (0, 1)");
  if (backtracking_steps < 0) throw ConfigError(options.where() + ": backtracking_steps must be >= 0");
}

double flip_free_step(const UnfoldingDomain& domain, const std::vector<double>& direction) {
  double step = std::numeric_limits<double>::infinity();
  for (const Face& f : domain.triangles) {
    const Vec2 a = domain.uv[f[0]], b = domain.uv[f[1]], c = domain.uv[f[2]];
    const Vec2 da(direction[2 * f[0]], direction[2 * f[0] + 1]), db(direction[2 * f[1]], direction[2 * f[1] + 1]),
        dc(direction[2 * f[2]], direction[2 * f[2] + 1]);
    const Vec2 e1 = b - a, e2 = c - a, d1 = db - da, d2 = dc - da;
    auto cross = [](const Vec2& x, const Vec2& y) { return x.x() * y.y() - x.y() * y.x(); };
    // Twice the area along the step: c0 + c1 t + c2 t²; the first positive root bounds t.
    const double c0 = cross(e1, e2), c1 = cross(e1, d2) + cross(d1, e2), c2 = cross(d1, d2);
    double root = std::numeric_limits<double>::infinity();
    if (std::abs(c2) <= 1e-14 * (std::abs(c1) + std::abs(c0))) {
      if (c1 < 0.0) root = -c0 / c1;
    } else {
      const double discriminant = c1 * c1 - 4.0 * c0 * c2;
      if (discriminant >= 0.0) {
        const double s = std::sqrt(discriminant);
        // Numerically stable roots.
        const double q = -0.5 * (c1 + (c1 >= 0.0 ? s : -s));
        for (double r : {q / c2, q != 0.0 ? c0 / q : std::numeric_limits<double>::infinity()})
          if (r > 0.0) root = std::min(root, r);
      }
    }
    step = std::min(step, root);
  }
  return step;
}

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// A PSD Hessian block of A_t · density for chart triangle t (without the ρ factor).
Matrix6 triangle_hessian(const UnfoldingDomain& domain, const StretchMetric& metric, int t) {
  const Face& f = domain.triangles[t];
  const SurfaceTriangle& surface = domain.surface[t];
  const UVTriangle uv = {domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]};
  Matrix6 hessian = Matrix6::Zero();
  if (!(surface.area > 0.0)) return hessian;
  if (metric.is_sum_of_squares()) {
    const int n = metric.num_residuals();
    double residuals[8];
    Eigen::Matrix<double, 8, 6, Eigen::RowMajor> jacobian;
    metric.residuals(surface, uv, residuals, jacobian.data());
    hessian = 2.0 * surface.area * jacobian.topRows(n).transpose() * jacobian.topRows(n);
    return hessian;
  }
  double scale = 0.0;
  for (int k = 0; k < 3; ++k) scale = std::max(scale, (uv[(k + 1) % 3] - uv[k]).norm());
  const double h = 1e-6 * scale;
  for (int i = 0; i < 6; ++i) {
    UVTriangle plus = uv, minus = uv;
    plus[i / 2][i % 2] += h;
    minus[i / 2][i % 2] -= h;
    Vector6 gp, gm;
    metric.energy(surface, plus, gp);
    metric.energy(surface, minus, gm);
    hessian.col(i) = surface.area * (gp - gm) / (2.0 * h);
  }
  hessian = 0.5 * (hessian + hessian.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<Matrix6> eigen(hessian);
  if (eigen.info() != Eigen::Success || !hessian.allFinite()) return Matrix6::Zero();
  const Vector6 values = eigen.eigenvalues().cwiseMax(0.0);
  return eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
}

}  // namespace

OptimizationReport ProjectedNewtonOptimizer::optimize(UnfoldingDomain& domain, const StretchMetric& metric,
                                                      std::uint64_t, Progress& progress) const {
  // Buffers kept across iterations: reallocating them each time costs more than the assembly.
  std::vector<Matrix6> blocks;
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<double> gradient, direction;
  std::vector<Vec2> start;
  auto iteration = [&](int, const UnfoldingObjective& objective) {
    const int num_uv = static_cast<int>(domain.uv.size());
    std::vector<int> variable(num_uv, -1);
    int count = 0;
    for (int v = 0; v < num_uv; ++v)
      if (domain.movable[v] && domain.vertex_triangles.row_size(v) > 0) variable[v] = count++;
    if (count == 0) return;
    const double energy = objective.gradient(gradient);
    if (!std::isfinite(energy)) return;
    const UnfoldingObjective::Sums sums = objective.sums();
    const double hessian_scale = objective.uses_global_scale() ? sums.uv_area / domain.surface_area : 1.0;

    blocks.resize(domain.num_chart_triangles);
    tbb::parallel_for(0, domain.num_chart_triangles, [&](int t) { blocks[t] = triangle_hessian(domain, metric, t); });

    triplets.clear();
    triplets.reserve(36 * static_cast<size_t>(domain.num_chart_triangles) + 4 * count);
    std::vector<double> diagonal(2 * count, 0.0);
    for (int t = 0; t < domain.num_chart_triangles; ++t) {
      const Face& f = domain.triangles[t];
      for (int i = 0; i < 6; ++i) {
        const int row = variable[f[i / 2]];
        if (row < 0) continue;
        for (int j = 0; j < 6; ++j) {
          const int col = variable[f[j / 2]];
          if (col < 0) continue;
          const double value = hessian_scale * blocks[t](i, j);
          triplets.emplace_back(2 * row + i % 2, 2 * col + j % 2, value);
          if (2 * row + i % 2 == 2 * col + j % 2) diagonal[2 * row + i % 2] += value;
        }
      }
    }
    double mean_diagonal = 0.0;
    for (double d : diagonal) mean_diagonal += d;
    mean_diagonal = mean_diagonal > 0.0 ? mean_diagonal / diagonal.size() : 1.0;
    // Scaffold edges as springs (each counted once per triangle side; fixed ends pull to zero).
    const double stiffness = options_.scaffold_stiffness * mean_diagonal;
    for (int t = domain.num_chart_triangles; t < static_cast<int>(domain.triangles.size()); ++t) {
      const Face& f = domain.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const int a = variable[f[k]], b = variable[f[(k + 1) % 3]];
        for (int c = 0; c < 2; ++c) {
          if (a >= 0) triplets.emplace_back(2 * a + c, 2 * a + c, stiffness);
          if (b >= 0) triplets.emplace_back(2 * b + c, 2 * b + c, stiffness);
          if (a >= 0 && b >= 0) {
            triplets.emplace_back(2 * a + c, 2 * b + c, -stiffness);
            triplets.emplace_back(2 * b + c, 2 * a + c, -stiffness);
          }
        }
      }
    }
    // A tiny ridge keeps the system definite where the energy is flat.
    for (int i = 0; i < 2 * count; ++i) triplets.emplace_back(i, i, 1e-9 * mean_diagonal);
    Eigen::SparseMatrix<double> hessian(2 * count, 2 * count);
    hessian.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::VectorXd rhs(2 * count);
    for (int v = 0; v < num_uv; ++v)
      if (variable[v] >= 0) {
        rhs[2 * variable[v]] = -gradient[2 * v];
        rhs[2 * variable[v] + 1] = -gradient[2 * v + 1];
      }
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(hessian);
    Eigen::VectorXd step = solver.info() == Eigen::Success ? Eigen::VectorXd(solver.solve(rhs)) : rhs;
    if (!step.allFinite() || step.dot(rhs) <= 0.0) step = rhs / mean_diagonal;

    direction.assign(2 * num_uv, 0.0);
    for (int v = 0; v < num_uv; ++v)
      if (variable[v] >= 0) {
        direction[2 * v] = step[2 * variable[v]];
        direction[2 * v + 1] = step[2 * variable[v] + 1];
      }
    double t = std::min(1.0, options_.kernel_fraction * flip_free_step(domain, direction));
    start = domain.uv;
    const double slope = -step.dot(rhs);
    for (int k = 0; k <= options_.backtracking_steps; ++k, t *= 0.5) {
      for (int v = 0; v < num_uv; ++v)
        if (variable[v] >= 0) domain.uv[v] = start[v] + t * Vec2(direction[2 * v], direction[2 * v + 1]);
      const double trial = objective.total();
      if (trial < energy && trial <= energy + 1e-4 * t * slope) return;
    }
    domain.uv = start;
  };
  return run_sweeps(domain, metric, options_.sweeps, iteration, "projected-newton", progress);
}

}  // namespace fa
