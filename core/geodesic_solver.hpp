#pragma once
// Geodesic distances on a triangle mesh behind one interface, so AGD, farthest-point sampling, the
// Reeb graph and feature regions can run on either backend: fast marching (Kimmel & Sethian 1998,
// the paper's method, the default) or the heat method (Crane, Weischedel & Wardetzky 2013).
// A solver precomputes everything that depends only on the mesh once; every query is const and may
// run concurrently from several threads.

#include <limits>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/mesh.hpp"
#include "core/topology.hpp"

namespace fa {

enum class GeodesicBackend { FastMarching, Heat };

//! "fast-marching" or "heat" (the CLI and YAML spelling). \throw ConfigError for any other name.
GeodesicBackend parse_geodesic_backend(std::string_view name);
std::string_view geodesic_backend_name(GeodesicBackend backend);

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

class GeodesicSolver {
 public:
  virtual ~GeodesicSolver() = default;

  //! #V distances along the surface to the nearest of `sources`; kUnreachable on vertices that no
  //! source reaches (other components, isolated vertices). Thread-safe.
  //! \throw InputError if a source is out of range or an isolated vertex (no incident face),
  //!        naming the vertex; or if `sources` is empty.
  virtual std::vector<double> distances(std::span<const int> sources) const = 0;

  //! Where the distance from `source` is smaller than `nearest[v]`, sets nearest[v] to it and
  //! nearest_source[v] = source (both #V). This is the step of farthest-point sampling; a backend
  //! may compute it faster than a full distances() call by not marching beyond the new source's
  //! region. Thread-safe. \throw InputError as distances().
  virtual void lower_distances(int source, std::vector<double>& nearest,
                               std::vector<int>& nearest_source) const;

  virtual int num_vertices() const = 0;
};

//! Checks what every backend requires of a source vertex: in range (0 .. isolated.size()) and not
//! isolated (`isolated`: #V flags, no incident face). \throw InputError naming the vertex; also
//! when `sources` is empty.
void check_geodesic_sources(std::span<const int> sources, std::span<const char> isolated);

//! A solver for `mesh` using `backend`. The solver keeps what it needs; `mesh` may go away.
std::unique_ptr<GeodesicSolver> make_geodesic_solver(const Mesh& mesh, GeodesicBackend backend);
//! The same where the mesh's connectivity is built already (fast marching reuses it).
std::unique_ptr<GeodesicSolver> make_geodesic_solver(const Mesh& mesh, const Topology& topology,
                                                     GeodesicBackend backend);

}  // namespace fa
