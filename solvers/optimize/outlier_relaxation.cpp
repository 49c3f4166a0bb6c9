#include "solvers/optimize/outlier_relaxation.hpp"

#include "solvers/optimize/parallel_newton.hpp"

namespace fa {

int relax_outlier_triangles(UnfoldingDomain& domain, const UnfoldingObjective& objective,
                            const OutlierRelaxationOptions& options) {
  const int num_chart = domain.num_chart_triangles;
  if (options.rounds <= 0 || num_chart == 0) return 0;
  std::vector<Vec2> measured = domain.uv;
  if (objective.uses_global_scale() && !(objective.scale_to_surface_area(measured) > 0.0)) return 0;
  std::vector<double> energy(num_chart);
  double total = 0.0;
  for (int t = 0; t < num_chart; ++t) {
    const Face& f = domain.triangles[t];
    Eigen::Matrix<double, 6, 1> unused;
    energy[t] = domain.surface[t].area *
                objective.metric().energy(domain.surface[t], {measured[f[0]], measured[f[1]], measured[f[2]]}, unused);
    total += energy[t];
  }
  if (!std::isfinite(total)) return 0;  // a flipped triangle: nothing local to improve on

  std::vector<char> chosen(domain.uv.size(), 0);
  const double threshold = options.factor * total / num_chart;
  for (int t = 0; t < num_chart; ++t)
    if (energy[t] > threshold)
      for (int v : domain.triangles[t]) chosen[v] = 1;
  for (int ring = 0; ring < options.rings; ++ring) {
    std::vector<char> grown = chosen;
    for (int v = 0; v < static_cast<int>(chosen.size()); ++v)
      if (chosen[v])
        for (int t : domain.vertex_triangles.row(v))
          for (int w : domain.triangles[t]) grown[w] = 1;
    chosen.swap(grown);
  }
  std::vector<int> vertices;
  for (int v = 0; v < static_cast<int>(chosen.size()); ++v)
    if (chosen[v] && domain.movable[v] && domain.vertex_triangles.row_size(v) > 0) vertices.push_back(v);
  if (vertices.empty()) return 0;
  relax_vertices(domain, objective, vertices, ParallelNewtonOptions{}, options.rounds);
  return static_cast<int>(vertices.size());
}

}  // namespace fa
