#include "core/proxy_geodesics.hpp"

#include <algorithm>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/topology.hpp"

namespace fa {

void check_proxy_geodesics_options(const ProxyGeodesicsOptions& options) {
  if (options.min_faces < 0) throw ConfigError("proxy min_faces must be >= 0, got " + std::to_string(options.min_faces));
  if (options.faces < 1000) throw ConfigError("proxy faces must be >= 1000, got " + std::to_string(options.faces));
}

ProxyGeodesicSolver::ProxyGeodesicSolver(const Mesh& mesh, const ProxyGeodesicsOptions& options,
                                         GeodesicBackend backend)
    : ProxyGeodesicSolver(mesh, build_topology(mesh), options, backend) {}

ProxyGeodesicSolver::ProxyGeodesicSolver(const Mesh& mesh, const Topology& topology,
                                         const ProxyGeodesicsOptions& options, GeodesicBackend backend)
    : proxy_(decimate_proxy(mesh, topology, options.faces)),
      coarse_(make_geodesic_solver(proxy_.mesh, backend)),
      isolated_(mesh.positions.size(), 0) {
  const int nv = static_cast<int>(isolated_.size());
  const int np = proxy_.mesh.num_vertices();
  users_.offsets.assign(np + 1, 0);
  for (int v = 0; v < nv; ++v) {
    const ProxyCarrier& carrier = proxy_.carriers[v];
    isolated_[v] = carrier.corner[0] < 0 ? 1 : 0;
    for (int j = 0; j < 3; ++j)
      if (carrier.weight[j] > 0.0f) ++users_.offsets[carrier.corner[j] + 1];
  }
  for (int p = 0; p < np; ++p) users_.offsets[p + 1] += users_.offsets[p];
  users_.list.resize(users_.offsets[np]);
  std::vector<int> fill(users_.offsets.begin(), users_.offsets.end() - 1);
  for (int v = 0; v < nv; ++v)
    for (int j = 0; j < 3; ++j)
      if (proxy_.carriers[v].weight[j] > 0.0f) users_.list[fill[proxy_.carriers[v].corner[j]]++] = v;
}

void ProxyGeodesicSolver::lower_distances(int source, std::vector<double>& nearest,
                                          std::vector<int>& nearest_source) const {
  const int sources[] = {source};
  check_geodesic_sources(sources, isolated_);
  const int np = proxy_.mesh.num_vertices();
  std::vector<double> coarse(np);
  for (int p = 0; p < np; ++p) coarse[p] = nearest[proxy_.fine_vertex[p]];
  const std::vector<double> before = coarse;
  std::vector<int> coarse_source(np, -1);  // the proxy's own record, not needed here
  coarse_->lower_distances(proxy_.carriers[source].nearest(), coarse, coarse_source);
  for (int p = 0; p < np; ++p) {
    if (!(coarse[p] < before[p])) continue;
    for (int v : users_.row(p)) {
      const ProxyCarrier& carrier = proxy_.carriers[v];
      double value = 0.0;
      for (int j = 0; j < 3; ++j)
        if (carrier.weight[j] > 0.0f) value += carrier.weight[j] * coarse[carrier.corner[j]];
      if (value < nearest[v]) nearest[v] = value;
      const int corner = carrier.nearest();
      if (coarse[corner] < before[corner]) nearest_source[v] = source;
    }
  }
  nearest[source] = 0.0;
  nearest_source[source] = source;
}

std::vector<double> ProxyGeodesicSolver::proxy_distances(std::span<const int> sources) const {
  check_geodesic_sources(sources, isolated_);
  std::vector<int> coarse_sources;
  coarse_sources.reserve(sources.size());
  for (int s : sources) coarse_sources.push_back(proxy_.carriers[s].nearest());
  std::sort(coarse_sources.begin(), coarse_sources.end());
  coarse_sources.erase(std::unique(coarse_sources.begin(), coarse_sources.end()), coarse_sources.end());
  return coarse_->distances(coarse_sources);
}

std::vector<double> ProxyGeodesicSolver::distances(std::span<const int> sources) const {
  const std::vector<double> coarse = proxy_distances(sources);
  const int nv = num_vertices();
  std::vector<double> fine(nv, kUnreachable);
  tbb::parallel_for(tbb::blocked_range<int>(0, nv), [&](const tbb::blocked_range<int>& range) {
    for (int v = range.begin(); v < range.end(); ++v) {
      const ProxyCarrier& carrier = proxy_.carriers[v];
      if (carrier.corner[0] < 0) continue;
      double value = 0.0;
      for (int j = 0; j < 3; ++j)
        if (carrier.weight[j] > 0.0f) value += carrier.weight[j] * coarse[carrier.corner[j]];
      fine[v] = value;
    }
  });
  for (int s : sources) fine[s] = 0.0;
  return fine;
}

std::unique_ptr<GeodesicSolver> make_distance_field_solver(const Mesh& mesh, GeodesicBackend backend,
                                                           const ProxyGeodesicsOptions& proxy) {
  check_proxy_geodesics_options(proxy);
  if (proxy.min_faces > 0 && mesh.num_faces() >= proxy.min_faces && mesh.num_faces() > proxy.faces) {
    const Topology topology = build_topology(mesh);
    if (find_manifold_defects(mesh, topology).oriented_manifold())
      return std::make_unique<ProxyGeodesicSolver>(mesh, topology, proxy, backend);
    return make_geodesic_solver(mesh, topology, backend);
  }
  return make_geodesic_solver(mesh, backend);
}

}  // namespace fa
