#include "core/geodesic_solver.hpp"

#include <string>

#include "core/errors.hpp"
#include "core/fast_marching.hpp"
#include "core/heat_method.hpp"

namespace fa {

GeodesicBackend parse_geodesic_backend(std::string_view name) {
  if (name == "fast-marching") return GeodesicBackend::FastMarching;
  if (name == "heat") return GeodesicBackend::Heat;
  throw ConfigError("unknown geodesic solver '" + std::string(name) + "' (expected fast-marching or heat)");
}

std::string_view geodesic_backend_name(GeodesicBackend backend) {
  return backend == GeodesicBackend::Heat ? "heat" : "fast-marching";
}

void check_geodesic_sources(std::span<const int> sources, std::span<const char> isolated) {
  if (sources.empty()) throw InputError("geodesic distances need at least one source vertex");
  for (const int source : sources) {
    if (source < 0 || source >= static_cast<int>(isolated.size()))
      throw InputError("geodesic source vertex " + std::to_string(source) + " is out of range (the mesh has " +
                       std::to_string(isolated.size()) + " vertices)");
    if (isolated[source])
      throw InputError("geodesic source vertex " + std::to_string(source) +
                       " is isolated (no incident face): distances from it are undefined");
  }
}

void GeodesicSolver::lower_distances(int source, std::vector<double>& nearest,
                                     std::vector<int>& nearest_source) const {
  const int sources[] = {source};
  const std::vector<double> distance = distances(sources);
  for (size_t v = 0; v < distance.size(); ++v)
    if (distance[v] < nearest[v]) {
      nearest[v] = distance[v];
      nearest_source[v] = source;
    }
}

std::unique_ptr<GeodesicSolver> make_geodesic_solver(const Mesh& mesh, GeodesicBackend backend) {
  if (backend == GeodesicBackend::Heat) return std::make_unique<HeatMethodSolver>(mesh);
  return std::make_unique<FastMarchingSolver>(mesh);
}

std::unique_ptr<GeodesicSolver> make_geodesic_solver(const Mesh& mesh, const Topology& topology,
                                                     GeodesicBackend backend) {
  if (backend == GeodesicBackend::Heat) return std::make_unique<HeatMethodSolver>(mesh);
  return std::make_unique<FastMarchingSolver>(mesh, topology);
}

}  // namespace fa
