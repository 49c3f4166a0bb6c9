#include "solvers/optimize/patch_untangling.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace fa {
namespace {

bool is_inner_chart_vertex(const UnfoldingDomain& domain, int v) {
  if (!domain.movable[v] || v >= domain.num_chart_vertices || domain.vertex_triangles.row_size(v) == 0) return false;
  for (int t : domain.vertex_triangles.row(v))
    if (!domain.is_chart_triangle(t)) return false;
  return true;
}

//! The vertices that move and the triangles they touch, with each triangle's reference shape.
struct Patch {
  std::vector<int> free;
  std::vector<int> slot;  //!< per domain vertex: its index in `free`, or −1
  std::vector<int> triangles;
  std::vector<Matrix2> reference_inverse;  //!< (s·X)⁻¹, X the 3D triangle's edges, s the patch's scale
  std::vector<double> weight;              //!< 3D area over the patch's 3D area
};

Patch grow_patch(const UnfoldingDomain& domain, const std::vector<int>& seeds, int rings) {
  const int n = static_cast<int>(domain.uv.size());
  std::vector<char> reached(n, 0);
  std::vector<int> frontier;
  for (int v : seeds)
    if (!reached[v]) reached[v] = 1, frontier.push_back(v);
  for (int ring = 0; ring < rings && !frontier.empty(); ++ring) {
    std::vector<int> next;
    for (int v : frontier)
      for (int t : domain.vertex_triangles.row(v))
        for (int w : domain.triangles[t])
          if (!reached[w]) reached[w] = 1, next.push_back(w);
    frontier.swap(next);
  }
  Patch patch;
  patch.slot.assign(n, -1);
  for (int v = 0; v < n; ++v)
    if (reached[v] && is_inner_chart_vertex(domain, v)) {
      patch.slot[v] = static_cast<int>(patch.free.size());
      patch.free.push_back(v);
    }
  std::vector<char> taken(domain.triangles.size(), 0);
  for (int v : patch.free)
    for (int t : domain.vertex_triangles.row(v))
      if (!taken[t]) taken[t] = 1, patch.triangles.push_back(t);
  std::sort(patch.triangles.begin(), patch.triangles.end());
  double uv_area = 0.0, surface_area = 0.0;
  for (int t : patch.triangles) {
    uv_area += std::abs(signed_area(uv_triangle(domain, t)));
    surface_area += domain.surface[t].area;
  }
  const double scale = surface_area > 0.0 && uv_area > 0.0 ? std::sqrt(uv_area / surface_area) : 1.0;
  for (int t : patch.triangles) {
    const Matrix2 x = scale * surface_edges(domain.surface[t]);
    patch.reference_inverse.push_back(x.inverse());
    patch.weight.push_back(surface_area > 0.0 ? domain.surface[t].area / surface_area : 0.0);
  }
  return patch;
}

//! χ(D, ε) = (D + √(ε² + D²)) / 2, written so that it does not cancel to 0 for D ≪ −ε.
double chi(double d, double epsilon) {
  const double root = std::sqrt(epsilon * epsilon + d * d);
  return d >= 0.0 ? 0.5 * (d + root) : 0.5 * epsilon * epsilon / (root - d);
}

//! Σ weight · ((1 − θ)·|J|² + θ·(det J² + 1)) / χ(det J, ε) over the patch's triangles, J the map
//! from the reference shape to the UVs, as a function of the free vertices' UVs.
class FoldoverFreeEnergy : public ceres::FirstOrderFunction {
 public:
  FoldoverFreeEnergy(const UnfoldingDomain& domain, const Patch& patch, double theta, const double& epsilon)
      : domain_(domain), patch_(patch), theta_(theta), epsilon_(epsilon) {}

  int NumParameters() const override { return 2 * static_cast<int>(patch_.free.size()); }

  bool Evaluate(const double* parameters, double* cost, double* gradient) const override {
    if (gradient) std::fill(gradient, gradient + NumParameters(), 0.0);
    *cost = 0.0;
    auto position = [&](int v) {
      const int s = patch_.slot[v];
      return s >= 0 ? Vec2(parameters[2 * s], parameters[2 * s + 1]) : domain_.uv[v];
    };
    for (size_t k = 0; k < patch_.triangles.size(); ++k) {
      const Face& f = domain_.triangles[patch_.triangles[k]];
      const Vec2 p0 = position(f[0]);
      Matrix2 edges;
      edges.col(0) = position(f[1]) - p0;
      edges.col(1) = position(f[2]) - p0;
      const Matrix2 j = edges * patch_.reference_inverse[k];
      const double det = j.determinant(), squared = j.squaredNorm();
      const double barrier = chi(det, epsilon_), root = std::sqrt(epsilon_ * epsilon_ + det * det);
      const double density = ((1.0 - theta_) * squared + theta_ * (det * det + 1.0)) / barrier;
      *cost += patch_.weight[k] * density;
      if (!gradient) continue;
      // dχ/dD = χ / √(ε² + D²), so d(density)/dD = 2θD/χ − density/√(ε² + D²).
      Matrix2 cofactor;
      cofactor << j(1, 1), -j(1, 0), -j(0, 1), j(0, 0);
      const Matrix2 d_j = (2.0 * (1.0 - theta_) / barrier) * j +
                          (2.0 * theta_ * det / barrier - density / root) * cofactor;
      const Matrix2 d_edges = patch_.weight[k] * d_j * patch_.reference_inverse[k].transpose();
      const Vec2 corner[3] = {-d_edges.col(0) - d_edges.col(1), d_edges.col(0), d_edges.col(1)};
      for (int c = 0; c < 3; ++c) {
        const int s = patch_.slot[f[c]];
        if (s < 0) continue;
        gradient[2 * s] += corner[c].x();
        gradient[2 * s + 1] += corner[c].y();
      }
    }
    return std::isfinite(*cost);
  }

 private:
  const UnfoldingDomain& domain_;
  const Patch& patch_;
  double theta_;
  const double& epsilon_;  // the schedule's current ε, changed between minimizations
};

double smallest_determinant(const UnfoldingDomain& domain, const Patch& patch) {
  double smallest = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < patch.triangles.size(); ++k) {
    const UVTriangle uv = uv_triangle(domain, patch.triangles[k]);
    smallest = std::min(smallest, (uv_edges(uv) * patch.reference_inverse[k]).determinant());
  }
  return smallest;
}

bool all_robust(const UnfoldingDomain& domain, const std::vector<int>& triangles) {
  for (int t : triangles)
    if (!is_robustly_oriented(uv_triangle(domain, t))) return false;
  return true;
}

//! The ε schedule of Garanzha et al. on one patch; whether every patch triangle ends robust.
bool untangle_patch(UnfoldingDomain& domain, const Patch& patch, const PatchUntanglingOptions& options) {
  if (patch.free.empty()) return false;
  std::vector<double> x(2 * patch.free.size());
  for (size_t s = 0; s < patch.free.size(); ++s) {
    x[2 * s] = domain.uv[patch.free[s]].x();
    x[2 * s + 1] = domain.uv[patch.free[s]].y();
  }
  auto write_back = [&] {
    for (size_t s = 0; s < patch.free.size(); ++s) domain.uv[patch.free[s]] = Vec2(x[2 * s], x[2 * s + 1]);
  };
  double epsilon = std::max(1e-3, 0.2 * std::abs(std::min(0.0, smallest_determinant(domain, patch))));
  // The problem owns its function; ε is read through the reference at every evaluation.
  ceres::GradientProblem problem(new FoldoverFreeEnergy(domain, patch, options.area_weight, epsilon));
  ceres::GradientProblemSolver::Options solver;
  solver.line_search_direction_type = ceres::LBFGS;
  solver.max_num_iterations = 200;
  solver.logging_type = ceres::SILENT;
  solver.function_tolerance = 1e-10;
  solver.gradient_tolerance = 1e-12;
  for (int round = 0; round < options.rounds; ++round) {
    double before = 0.0, after = 0.0;
    problem.Evaluate(x.data(), &before, nullptr);
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(solver, problem, x.data(), &summary);
    problem.Evaluate(x.data(), &after, nullptr);
    write_back();
    // Once every triangle is robust, the rounds go on while the energy still falls: with ε near 0
    // it is the true barrier, which opens the triangles that have only just unfolded.
    const bool robust = all_robust(domain, patch.triangles);
    if (robust && !(after < (1.0 - 1e-3) * before)) return true;
    // ε shrinks fast while the energy falls fast, and goes to (almost) 0 once no triangle is
    // folded by more than the barrier's slack.
    const double smallest = smallest_determinant(domain, patch);
    const double progress = before > 0.0 && std::isfinite(after) ? std::max(0.1, 1.0 - after / before) : 0.1;
    const double target = (1.0 - progress) * chi(smallest, epsilon);
    epsilon = smallest < target ? 2.0 * std::sqrt(target * (target - smallest)) : 1e-8;
    if (robust && round + 1 == options.rounds) return true;
  }
  return false;
}

}  // namespace

bool untangle_patches(UnfoldingDomain& domain, const PatchUntanglingOptions& options) {
  std::vector<int> folded, seeds;
  for (int t = 0; t < static_cast<int>(domain.triangles.size()); ++t)
    if (!is_robustly_oriented(uv_triangle(domain, t))) {
      folded.push_back(t);
      for (int v : domain.triangles[t]) seeds.push_back(v);
    }
  if (folded.empty()) return domain_is_embedded(domain);
  const std::vector<Vec2> before = domain.uv;
  for (int rings = std::max(1, options.rings); rings <= options.max_rings; rings *= 2) {
    const Patch patch = grow_patch(domain, seeds, rings);
    if (static_cast<int>(patch.free.size()) > options.max_vertices) break;
    // Only the patch's triangles moved, and they are robust: a folded triangle with no corner
    // free to move may still be folded.
    if (untangle_patch(domain, patch, options) && all_robust(domain, folded) && domain_is_embedded(domain))
      return true;
    domain.uv = before;
  }
  return false;
}

}  // namespace fa
