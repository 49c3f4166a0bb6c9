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

AgdSources agd_sources(const GeodesicSolver& solver, std::span<const int> component, const AgdOptions& options) {
  const int count = options.sources;
  AgdSources result;
  const int size = static_cast<int>(component.size());
  if (count == 0 || count >= size) {
    result.vertices.assign(component.begin(), component.end());
    result.cell.resize(size);
    for (int i = 0; i < size; ++i) result.cell[i] = i;
    return result;
  }
  const int start = options.start == AgdStart::Seeded ? component[options.seed % component.size()] : component.front();
  FarthestPointSamples samples = farthest_point_samples(solver, count, start);
  result.vertices = std::move(samples.samples);
  result.cell.resize(size);
  for (int i = 0; i < size; ++i) result.cell[i] = samples.nearest_sample[component[i]];
  return result;
}

double agd_from_sum(double sum, double total_weight, int n) {
  if (n == 0) return sum;
  if (!(total_weight > 0.0)) return 0.0;  // a component of zero area: every distance is zero
  return n == 1 ? sum / total_weight : std::sqrt(sum / total_weight);
}

void normalize_agd(std::vector<double>& agd, std::span<const int> vertices) {
  double minimum = std::numeric_limits<double>::infinity();
  for (int v : vertices) minimum = std::min(minimum, agd[v]);
  for (int v : vertices) agd[v] = minimum > 0.0 ? agd[v] / minimum : 1.0;
}

std::vector<double> average_geodesic_distance(const Mesh& mesh, const AgdOptions& options,
                                              const Progress& progress) {
  const auto solver = make_distance_field_solver(mesh, options.backend, options.proxy);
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
    const AgdSources chosen = agd_sources(solver, vertices, options);
    std::vector<double> cell_area(chosen.vertices.size(), 0.0);
    for (size_t i = 0; i < vertices.size(); ++i) cell_area[chosen.cell[i]] += areas[vertices[i]];
    for (size_t i = 0; i < chosen.vertices.size(); ++i) sources.push_back({chosen.vertices[i], c, cell_area[i]});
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
        for (int i = first; i < last; ++i)
          if (sources[i].component == c) sum[v] = add_agd_term(sum[v], sources[i].weight, block_distances[i - first][v], exponent);
      }
    });
    progress.report("average geodesic distance", static_cast<double>(last) / num_sources);
  }

  std::vector<double> agd(num_vertices, std::numeric_limits<double>::quiet_NaN());
  for (int v = 0; v < num_vertices; ++v)
    if (vertex_component[v] >= 0) agd[v] = agd_from_sum(sum[v], component_weight[vertex_component[v]], exponent);
  for (const std::vector<int>& vertices : component_vertices) normalize_agd(agd, vertices);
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
