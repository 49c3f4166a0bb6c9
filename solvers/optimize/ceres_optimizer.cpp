#include "solvers/optimize/ceres_optimizer.hpp"

#include <cmath>

#include <ceres/ceres.h>

#include "core/errors.hpp"
#include "core/topology.hpp"
#include "solvers/optimize/serial_blas.hpp"
#include "solvers/unfold/scaffold_barrier.hpp"

namespace fa {

void CeresOptimizerOptions::read(OptionReader& options) {
  sweeps.read(options);
  options.read("iterations_per_round", iterations_per_round);
  options.read("scaffold_weight", scaffold_weight);
  if (iterations_per_round < 1) throw ConfigError(options.where() + ": iterations_per_round must be >= 1");
  if (!(scaffold_weight >= 0.0)) throw ConfigError(options.where() + ": scaffold_weight must be >= 0");
}

namespace {

UVTriangle corners(double const* const* parameters) {
  return {Vec2(parameters[0][0], parameters[0][1]), Vec2(parameters[1][0], parameters[1][1]),
          Vec2(parameters[2][0], parameters[2][1])};
}

// √A_t times the metric's residuals of one chart triangle; fails on a flip.
class ChartTriangleCost : public ceres::CostFunction {
 public:
  ChartTriangleCost(const StretchMetric& metric, const SurfaceTriangle& surface) : metric_(metric), surface_(surface) {
    set_num_residuals(metric.num_residuals());
    for (int k = 0; k < 3; ++k) mutable_parameter_block_sizes()->push_back(2);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const UVTriangle uv = corners(parameters);
    if (!is_well_oriented(uv)) return false;
    const int n = num_residuals();
    double jacobian[48];
    metric_.residuals(surface_, uv, residuals, jacobians ? jacobian : nullptr);
    const double weight = std::sqrt(surface_.area);
    for (int i = 0; i < n; ++i) residuals[i] *= weight;
    if (jacobians)
      for (int k = 0; k < 3; ++k) {
        if (!jacobians[k]) continue;
        for (int i = 0; i < n; ++i) {
          jacobians[k][2 * i] = weight * jacobian[6 * i + 2 * k];
          jacobians[k][2 * i + 1] = weight * jacobian[6 * i + 2 * k + 1];
        }
      }
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(residuals[i])) return false;
    return true;
  }

 private:
  const StretchMetric& metric_;
  SurfaceTriangle surface_;
};

// A scaffold triangle's barrier: √(w·A) times the entries of J and of J⁻¹, J the affine map from
// the triangle's shape where the round starts (area A) to its current one, so that ½Σr² is
// ½ w A · symmetric Dirichlet: at its minimum where the round starts, infinite as the triangle
// degenerates.
class ScaffoldBarrierResiduals {
 public:
  ScaffoldBarrierResiduals(const UVTriangle& rest, double weight) : root_(std::sqrt(weight * signed_area(rest))) {
    Eigen::Matrix2d edges;
    edges << rest[1] - rest[0], rest[2] - rest[0];
    inverse_ = edges.inverse();
  }
  template <typename T>
  bool operator()(const T* a, const T* b, const T* c, T* residuals) const {
    const T e00 = b[0] - a[0], e01 = c[0] - a[0], e10 = b[1] - a[1], e11 = c[1] - a[1];
    const T j00 = e00 * inverse_(0, 0) + e01 * inverse_(1, 0), j01 = e00 * inverse_(0, 1) + e01 * inverse_(1, 1);
    const T j10 = e10 * inverse_(0, 0) + e11 * inverse_(1, 0), j11 = e10 * inverse_(0, 1) + e11 * inverse_(1, 1);
    const T det = j00 * j11 - j01 * j10;  // > 0: ScaffoldBarrierCost checked the orientation
    residuals[0] = root_ * j00;
    residuals[1] = root_ * j01;
    residuals[2] = root_ * j10;
    residuals[3] = root_ * j11;
    residuals[4] = root_ * j11 / det;  // J⁻¹ = adj(J) / det
    residuals[5] = -root_ * j01 / det;
    residuals[6] = -root_ * j10 / det;
    residuals[7] = root_ * j00 / det;
    return true;
  }

 private:
  double root_;
  Eigen::Matrix2d inverse_;
};

// The barrier's residuals by automatic differentiation, after the exact orientation test every
// optimizer uses (is_well_oriented): a flip or degenerate triangle makes the evaluation fail.
class ScaffoldBarrierCost : public ceres::SizedCostFunction<8, 2, 2, 2> {
 public:
  ScaffoldBarrierCost(const UVTriangle& rest, double weight) : residuals_(new ScaffoldBarrierResiduals(rest, weight)) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    if (!is_well_oriented(corners(parameters))) return false;
    return residuals_.Evaluate(parameters, residuals, jacobians);
  }

 private:
  ceres::AutoDiffCostFunction<ScaffoldBarrierResiduals, 8, 2, 2, 2> residuals_;
};

// A scaffold triangle without barrier: no cost, but a flip makes the evaluation fail.
class ScaffoldTriangleCost : public ceres::SizedCostFunction<1, 2, 2, 2> {
 public:
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    if (!is_well_oriented(corners(parameters))) return false;
    residuals[0] = 0.0;
    if (jacobians)
      for (int k = 0; k < 3; ++k)
        if (jacobians[k]) jacobians[k][0] = jacobians[k][1] = 0.0;
    return true;
  }
};

// The area constraint of a chart measured at its 3D area A3 (UnfoldingScale::SurfaceArea), as
// the augmented Lagrangian's residual r = √w (A − A3) − μ/√w, whose ½r² is (w/2)(A − A3)² −
// μ (A − A3) + const: minimizing the absolute metric with it has the normalized objective's
// minimum. A is ½ Σ cross(p_a, p_b) over the chart's boundary half-edges (the interior ones
// cancel), so the residual depends on the boundary vertices only: one parameter block each.
class AreaConstraintCost : public ceres::CostFunction {
 public:
  //! `edges`: boundary half-edges as indices into the parameter blocks.
  AreaConstraintCost(std::vector<std::array<int, 2>> edges, int vertices, double target, double weight, double multiplier)
      : edges_(std::move(edges)), target_(target), weight_(weight), multiplier_(multiplier) {
    set_num_residuals(1);
    for (int k = 0; k < vertices; ++k) mutable_parameter_block_sizes()->push_back(2);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double root = std::sqrt(weight_);
    double area = 0.0;
    for (const auto& [a, b] : edges_) area += 0.5 * (parameters[a][0] * parameters[b][1] - parameters[a][1] * parameters[b][0]);
    residuals[0] = root * (area - target_) - multiplier_ / root;
    if (!jacobians) return true;
    for (int k = 0; k < static_cast<int>(parameter_block_sizes().size()); ++k)
      if (jacobians[k]) jacobians[k][0] = jacobians[k][1] = 0.0;
    for (const auto& [a, b] : edges_) {
      if (jacobians[a]) {
        jacobians[a][0] += 0.5 * root * parameters[b][1];
        jacobians[a][1] -= 0.5 * root * parameters[b][0];
      }
      if (jacobians[b]) {
        jacobians[b][0] -= 0.5 * root * parameters[a][1];
        jacobians[b][1] += 0.5 * root * parameters[a][0];
      }
    }
    return true;
  }

 private:
  std::vector<std::array<int, 2>> edges_;
  double target_, weight_, multiplier_;
};

// The boundary half-edges of the chart triangles, oriented as in their triangles.
std::vector<std::array<int, 2>> chart_boundary(const UnfoldingDomain& domain) {
  Mesh chart;
  chart.positions.resize(domain.uv.size(), Vec3::Zero());  // only the connectivity matters
  chart.faces.assign(domain.triangles.begin(), domain.triangles.begin() + domain.num_chart_triangles);
  std::vector<std::array<int, 2>> boundary;
  for (const std::vector<int>& loop : boundary_loops(chart, build_topology(chart)))
    for (size_t k = 0; k < loop.size(); ++k) boundary.push_back({loop[k], loop[(k + 1) % loop.size()]});
  return boundary;
}

// The whole objective over the movable vertices, for the gradient solvers, plus the scaffold
// barrier (scaffold_barrier.hpp) against the scaffold where the round starts.
class WholeObjective : public ceres::FirstOrderFunction {
 public:
  WholeObjective(UnfoldingDomain& domain, const UnfoldingObjective& objective, std::vector<int> variables,
                 double barrier_weight)
      : domain_(domain),
        objective_(objective),
        variables_(std::move(variables)),
        rest_(scaffold_rest_shapes(domain)),
        barrier_weight_(barrier_weight) {}
  int NumParameters() const override { return 2 * static_cast<int>(variables_.size()); }
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    for (size_t i = 0; i < variables_.size(); ++i)
      domain_.uv[variables_[i]] = Vec2(parameters[2 * i], parameters[2 * i + 1]);
    std::vector<double> full;
    *cost = objective_.gradient(full);
    if (!std::isfinite(*cost)) return false;
    if (barrier_weight_ > 0.0) *cost += scaffold_barrier(domain_, rest_, barrier_weight_, &full);
    if (!std::isfinite(*cost)) return false;
    if (gradient)
      for (size_t i = 0; i < variables_.size(); ++i) {
        gradient[2 * i] = full[2 * variables_[i]];
        gradient[2 * i + 1] = full[2 * variables_[i] + 1];
      }
    return true;
  }

 private:
  UnfoldingDomain& domain_;
  const UnfoldingObjective& objective_;
  std::vector<int> variables_;
  std::vector<SurfaceTriangle> rest_;
  double barrier_weight_;
};

// Levenberg-Marquardt on the metric's residuals. Measured at the chart's 3D area with
// `hold_area`, the layout is first scaled to that area (the objective does not change) and the
// area held by the constraint above on the chart's `boundary` half-edges, with the multiplier
// estimated where the round starts; without it the round minimizes the metric at the layout's
// own scale. The scaffold barrier is weighted as projected Newton's
// (ProjectedNewtonOptions::scaffold_weight).
void least_squares_round(UnfoldingDomain& domain, const UnfoldingObjective& objective,
                         const std::vector<std::array<int, 2>>& boundary, int iterations, double scaffold_weight,
                         bool hold_area) {
  const StretchMetric& metric = objective.metric();
  ceres::Problem problem;
  double multiplier = 0.0;
  if (objective.uses_global_scale() && hold_area && !(objective.scale_to_surface_area(domain.uv) > 0.0)) return;
  const UnfoldingObjective::Sums sums = objective.sums();
  if (objective.uses_global_scale() && hold_area) multiplier = -objective.area_derivative(sums);
  const double barrier_weight = scaffold_barrier_weight(scaffold_weight, objective.value(sums), domain);
  std::vector<double> parameters(2 * domain.uv.size());
  for (size_t v = 0; v < domain.uv.size(); ++v) {
    parameters[2 * v] = domain.uv[v].x();
    parameters[2 * v + 1] = domain.uv[v].y();
  }
  for (int t = 0; t < static_cast<int>(domain.triangles.size()); ++t) {
    const Face& f = domain.triangles[t];
    ceres::CostFunction* cost = nullptr;
    if (domain.is_chart_triangle(t))
      cost = new ChartTriangleCost(metric, domain.surface[t]);
    else if (barrier_weight > 0.0)
      cost = new ScaffoldBarrierCost({domain.uv[f[0]], domain.uv[f[1]], domain.uv[f[2]]}, barrier_weight);
    else
      cost = new ScaffoldTriangleCost;
    problem.AddResidualBlock(cost, nullptr, &parameters[2 * f[0]], &parameters[2 * f[1]], &parameters[2 * f[2]]);
  }
  if (objective.uses_global_scale() && hold_area) {
    std::vector<std::array<int, 2>> edges = boundary;
    std::vector<int> block_of(domain.uv.size(), -1);
    std::vector<double*> blocks;
    for (auto& edge : edges)
      for (int& v : edge) {
        if (block_of[v] < 0) {
          block_of[v] = static_cast<int>(blocks.size());
          blocks.push_back(&parameters[2 * v]);
        }
        v = block_of[v];
      }
    const int vertices = static_cast<int>(blocks.size());
    problem.AddResidualBlock(new AreaConstraintCost(std::move(edges), vertices, domain.surface_area,
                                                    1.0 / domain.surface_area, multiplier),
                             nullptr, blocks);
  }
  for (size_t v = 0; v < domain.uv.size(); ++v)
    if (!domain.movable[v] && problem.HasParameterBlock(&parameters[2 * v]))
      problem.SetParameterBlockConstant(&parameters[2 * v]);
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = iterations;
  options.num_threads = 1;  // Ceres's multi-threaded reductions are not bitwise reproducible
  options.logging_type = ceres::SILENT;
  // No test on the relative change of the cost: after a run of steps rejected for flips, the
  // first accepted one is tiny and would end the round right there (on a Floater start the
  // cost is dominated by a few hugely stretched triangles); the round runs its iterations.
  options.function_tolerance = 0.0;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  make_blas_serial();  // its sparse Cholesky is CHOLMOD's, over the same BLAS
  ceres::Solve(options, &problem, &summary);
  // Ceres keeps the parameters of the best accepted (hence flip-free) iterate.
  for (size_t v = 0; v < domain.uv.size(); ++v) domain.uv[v] = Vec2(parameters[2 * v], parameters[2 * v + 1]);
}

void gradient_round(UnfoldingDomain& domain, const UnfoldingObjective& objective, int iterations,
                    double scaffold_weight) {
  std::vector<int> variables;
  for (size_t v = 0; v < domain.uv.size(); ++v)
    if (domain.movable[v] && domain.vertex_triangles.row_size(static_cast<int>(v)) > 0)
      variables.push_back(static_cast<int>(v));
  std::vector<double> parameters(2 * variables.size());
  for (size_t i = 0; i < variables.size(); ++i) {
    parameters[2 * i] = domain.uv[variables[i]].x();
    parameters[2 * i + 1] = domain.uv[variables[i]].y();
  }
  std::vector<Vec2> start = domain.uv;
  const double barrier_weight = scaffold_barrier_weight(scaffold_weight, objective.total(), domain);
  ceres::GradientProblem problem(new WholeObjective(domain, objective, variables, barrier_weight));
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_num_iterations = iterations;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, parameters.data(), &summary);
  for (size_t i = 0; i < variables.size(); ++i) domain.uv[variables[i]] = Vec2(parameters[2 * i], parameters[2 * i + 1]);
  // The returned point is the best one Ceres accepted; keep the start if it is somehow worse.
  const double energy = objective.total();
  std::vector<Vec2> result = domain.uv;
  domain.uv = std::move(start);
  if (std::isfinite(energy) && energy <= objective.total()) domain.uv = std::move(result);
}

}  // namespace

OptimizationReport CeresOptimizer::optimize(UnfoldingDomain& domain, const StretchMetric& metric, std::uint64_t,
                                            Progress& progress) const {
  // Floater's map scaled to the chart's 3D area can cost 1e33 (a protrusion compressed by 1e8 then
  // carries triangles stretched by 1e4), where Levenberg-Marquardt cannot take a single step that
  // changes the cost in double precision; at the map's own scale the compressed start costs
  // little. So the first round runs there, the later ones at the 3D area.
  const std::vector<std::array<int, 2>> boundary =
      metric.is_sum_of_squares() ? chart_boundary(domain) : std::vector<std::array<int, 2>>{};
  auto round = [&](int sweep, const UnfoldingObjective& objective) {
    if (metric.is_sum_of_squares())
      least_squares_round(domain, objective, boundary, options_.iterations_per_round, options_.scaffold_weight,
                          sweep > 0);
    else
      gradient_round(domain, objective, options_.iterations_per_round, options_.scaffold_weight);
  };
  return run_sweeps(domain, metric, options_.sweeps, round, "ceres", progress);
}

}  // namespace fa
