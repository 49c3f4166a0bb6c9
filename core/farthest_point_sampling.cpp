#include "core/farthest_point_sampling.hpp"

#include <string>

#include "core/errors.hpp"

namespace fa {

FarthestPointSamples farthest_point_samples(const GeodesicSolver& solver, int count, int first_vertex) {
  if (count < 1)
    throw ConfigError("farthest-point sampling needs a positive sample count, got " + std::to_string(count));
  const int n = solver.num_vertices();
  FarthestPointSamples result;
  result.distance.assign(n, kUnreachable);
  std::vector<int> nearest_vertex(n, -1);
  int next = first_vertex;
  while (true) {
    solver.lower_distances(next, result.distance, nearest_vertex);
    result.samples.push_back(next);
    if (static_cast<int>(result.samples.size()) == count) break;
    next = -1;
    double farthest = 0.0;
    for (int v = 0; v < n; ++v)
      if (result.distance[v] != kUnreachable && result.distance[v] > farthest) {
        farthest = result.distance[v];
        next = v;
      }
    if (next < 0) break;  // every vertex of the component is a sample
  }
  // Samples are distinct vertices, so map each one back to its place in the order.
  std::vector<int> sample_index(n, -1);
  for (size_t i = 0; i < result.samples.size(); ++i) sample_index[result.samples[i]] = static_cast<int>(i);
  result.nearest_sample.assign(n, -1);
  for (int v = 0; v < n; ++v)
    if (nearest_vertex[v] >= 0) result.nearest_sample[v] = sample_index[nearest_vertex[v]];
  return result;
}

std::vector<int> farthest_point_sampling(const GeodesicSolver& solver, int count, int first_vertex) {
  return farthest_point_samples(solver, count, first_vertex).samples;
}

}  // namespace fa
