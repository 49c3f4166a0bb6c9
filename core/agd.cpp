#include "core/agd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"
#include "core/farthest_point_sampling.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

// Sources solved together before their distances are accumulated: bounds the memory to
// kSourceBlock distance fields and does not depend on the thread count (so neither does the
// order of the sums).
constexpr int kSourceBlock = 32;

struct WeightedSource {
  int vertex = -1;
  int component = -1;
  double weight = 0.0;  //!< area the source stands for
};

}  // namespace

void check_agd_options(const AgdOptions& options) {
  if (options.n < 0 || options.n > 2)
    throw ConfigError("AGD exponent n must be 1, 2 or 0 (infinity), got " + std::to_string(options.n));
  if (options.sources < 0)
    throw ConfigError("AGD source count must be positive or 0 (every vertex), got " +
                      std::to_string(options.sources));
}

std::vector<double> average_geodesic_distance(const Mesh& mesh, const AgdOptions& options,
                                              const Progress& progress) {
  const auto solver = make_geodesic_solver(mesh, options.backend);
  return average_geodesic_distance(mesh, *solver, options, progress);
}

std::vector<double> average_geodesic_distance(const Mesh& mesh, const GeodesicSolver& solver,
                                              const AgdOptions& options, const Progress& progress) {
  check_agd_options(options);
  if (mesh.num_faces() == 0) throw InputError("AGD: the mesh has no faces");
  const int num_vertices = mesh.num_vertices();
  const std::vector<double> areas = vertex_areas(mesh);
  const ComponentLabels components = connected_components(mesh);
  std::vector<int> vertex_component(num_vertices, -1);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (const int v : mesh.faces[f]) vertex_component[v] = components.face_component[f];
  std::vector<std::vector<int>> component_vertices(components.count);
  for (int v = 0; v < num_vertices; ++v)
    if (vertex_component[v] >= 0) component_vertices[vertex_component[v]].push_back(v);

  // Sources of every component, each weighted by the area of the vertices nearest to it.
  std::vector<WeightedSource> sources;
  for (int c = 0; c < components.count; ++c) {
    const std::vector<int>& vertices = component_vertices[c];
    const int size = static_cast<int>(vertices.size());
    if (options.sources == 0 || options.sources >= size) {
      for (const int v : vertices) sources.push_back({v, c, areas[v]});
      continue;
    }
    const FarthestPointSamples samples = farthest_point_samples(solver, options.sources, vertices.front());
    std::vector<double> cell_area(samples.samples.size(), 0.0);
    for (const int v : vertices) cell_area[samples.nearest_sample[v]] += areas[v];
    for (size_t i = 0; i < samples.samples.size(); ++i) sources.push_back({samples.samples[i], c, cell_area[i]});
  }
  std::vector<double> component_weight(components.count, 0.0);
  for (const WeightedSource& s : sources) component_weight[s.component] += s.weight;

  const int exponent = options.n;
  std::vector<double> sum(num_vertices, 0.0);
  const int num_sources = static_cast<int>(sources.size());
  std::vector<std::vector<double>> block_distances(std::min(kSourceBlock, num_sources));
  for (int first = 0; first < num_sources; first += kSourceBlock) {
    const int last = std::min(num_sources, first + kSourceBlock);
    tbb::parallel_for(first, last, [&](int i) {
      const int vertex[] = {sources[i].vertex};
      block_distances[i - first] = solver.distances(vertex);
    });
    // Each vertex adds its sources in source order, whichever thread runs it.
    tbb::parallel_for(tbb::blocked_range<int>(0, num_vertices), [&](const tbb::blocked_range<int>& range) {
      for (int v = range.begin(); v < range.end(); ++v) {
        const int c = vertex_component[v];
        for (int i = first; i < last; ++i) {
          if (sources[i].component != c) continue;
          const double g = block_distances[i - first][v];
          if (exponent == 0)
            sum[v] = std::max(sum[v], g);
          else
            sum[v] += sources[i].weight * (exponent == 1 ? g : g * g);
        }
      }
    });
    progress.report("average geodesic distance", static_cast<double>(last) / num_sources);
  }

  std::vector<double> agd(num_vertices, std::numeric_limits<double>::quiet_NaN());
  for (int v = 0; v < num_vertices; ++v) {
    const int c = vertex_component[v];
    if (c < 0) continue;
    if (exponent == 0)
      agd[v] = sum[v];
    else if (component_weight[c] > 0.0)
      agd[v] = exponent == 1 ? sum[v] / component_weight[c] : std::sqrt(sum[v] / component_weight[c]);
    else
      agd[v] = 0.0;  // a component of zero area: every distance is zero
  }
  std::vector<double> minimum(components.count, std::numeric_limits<double>::infinity());
  for (int v = 0; v < num_vertices; ++v)
    if (vertex_component[v] >= 0) minimum[vertex_component[v]] = std::min(minimum[vertex_component[v]], agd[v]);
  for (int v = 0; v < num_vertices; ++v) {
    const int c = vertex_component[v];
    if (c >= 0) agd[v] = minimum[c] > 0.0 ? agd[v] / minimum[c] : 1.0;
  }
  return agd;
}

std::vector<int> agd_local_maxima(const Mesh& mesh, const std::vector<double>& agd, double threshold) {
  return agd_local_maxima(build_topology(mesh), agd, threshold);
}

std::vector<int> agd_local_maxima(const Topology& topology, const std::vector<double>& agd, double threshold) {
  const int nv = topology.vertex_neighbors.num_rows();
  if (static_cast<int>(agd.size()) != nv)
    throw InputError("AGD local maxima: " + std::to_string(agd.size()) + " values for a mesh of " +
                     std::to_string(nv) + " vertices");
  std::vector<int> maxima;
  for (int v = 0; v < nv; ++v) {
    const auto neighbors = topology.vertex_neighbors.row(v);
    if (neighbors.empty() || !(agd[v] > threshold)) continue;
    if (std::all_of(neighbors.begin(), neighbors.end(), [&](int u) { return agd[v] > agd[u]; })) maxima.push_back(v);
  }
  std::stable_sort(maxima.begin(), maxima.end(), [&](int a, int b) { return agd[a] > agd[b]; });
  return maxima;
}

}  // namespace fa
