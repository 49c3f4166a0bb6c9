#include "core/proxy_geodesics.hpp"

#include <algorithm>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/errors.hpp"
#include "core/manifold_check.hpp"
#include "core/topology.hpp"

namespace fa {
namespace {

// The value at a fine vertex of a field on the proxy's vertices (corners of zero weight left out,
// so that an unreachable one does not make the sum NaN).
double carried(const ProxyCarrier& carrier, const std::vector<double>& coarse) {
  double value = 0.0;
  for (int j = 0; j < 3; ++j)
    if (carrier.weight[j] > 0.0f) value += carrier.weight[j] * coarse[carrier.corner[j]];
  return value;
}

}  // namespace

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
  for (size_t v = 0; v < isolated_.size(); ++v) isolated_[v] = proxy_.carriers[v].corner[0] < 0 ? 1 : 0;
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
      if (carrier.corner[0] >= 0) fine[v] = carried(carrier, coarse);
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
