#pragma once
// The average geodesic distance (Hilaga et al. 2001; Zhang, Mischaikow & Turk 2005, §3.1):
//   A_n(p) = ( integral over S of g(p, q)^n dq / area(S) )^(1/n),   AGD_n(p) = A_n(p) / min_q A_n(q),
// and A_inf(p) = max_q g(p, q). The integral is a sum over K evenly spaced source vertices
// (geodesic farthest-point sampling), each one weighted by the area of its geodesic Voronoi cell
// (vertex areas: one third of the incident faces), so with every vertex as a source it is the
// exact vertex-area quadrature of eq. 1. Distances are symmetric, so g(p, s) for all p comes from
// one geodesic solve per source.

#include <cstdint>
#include <span>
#include <vector>

#include "core/geodesic_solver.hpp"
#include "core/mesh.hpp"
#include "core/progress.hpp"
#include "core/proxy_geodesics.hpp"
#include "core/topology.hpp"

namespace fa {

//! The paper's minimal feature size: maxima of AGD above it are feature tips (§3.1, 1.4).
inline constexpr double kAgdFeatureThreshold = 1.4;

//! Where farthest-point sampling starts on each component.
enum class AgdStart {
  FirstVertex,  //!< the component's first vertex (lowest index): the same sources for every seed
  Seeded,       //!< the vertex at position `seed` mod #V of the component's vertex list
};

struct AgdOptions {
  //! The exponent n of AGD_n: 1, 2 (the paper's choice) or 0 for infinity.
  int n = 2;
  //! Sources per connected component (farthest-point sampling); 0 = every vertex (exact, #V
  //! solves). Default 128, the smallest K from which the maximum error of AGD_1 and AGD_2 against
  //! all-vertex AGD stays within 1 % of AGD's range on bunny_7k.off and cow.off (max error in % of
  //! the range, AGD_2, bunny / cow; full table with AGD_1 and AGD_inf in bench/README.md):
  //!   K = 16: 6.7 / 7.3,  32: 1.3 / 2.8,  64: 0.96 / 0.78,  96: 0.76 / 1.05,  128: 0.67 / 0.77,
  //!   256: 0.26 / 0.26.
  //! AGD_inf converges slowly (its error is about the sampling radius over the diameter: 14 % /
  //! 4 % at K = 128); use sources = 0 when n = 0 must be accurate.
  int sources = 128;
  GeodesicBackend backend = GeodesicBackend::FastMarching;
  AgdStart start = AgdStart::FirstVertex;
  std::uint64_t seed = 1;  //!< picks the first source when start is Seeded
  //! Not in the paper: large surfaces take their distance fields from a decimated proxy
  //! (core/proxy_geodesics.hpp; from 200k faces, proxy of 50k).
  ProxyGeodesicsOptions proxy = {};
};

//! \throw ConfigError for n not in {0, 1, 2} or sources < 0.
void check_agd_options(const AgdOptions& options);

//! The quadrature's sources on one connected component.
struct AgdSources {
  std::vector<int> vertices;  //!< the source vertices, in the order taken
  //! Per vertex of the component (same order): index of its source's cell. Not per mesh vertex:
  //! a soup of many small components would then cost #components × #V.
  std::vector<int> cell;
};

//! Every vertex of `component` (its vertices, ascending) when options.sources is 0 or at least
//! their number, else options.sources farthest-point samples from the vertex options.start
//! names, each cell the vertices nearest to its source.
AgdSources agd_sources(const GeodesicSolver& solver, std::span<const int> component, const AgdOptions& options);

//! One source's contribution to a vertex's running sum of A_n: weight · g^n, or the maximum of the
//! distances for n = 0.
inline double add_agd_term(double sum, double weight, double g, int n) {
  if (n == 0) return sum > g ? sum : g;
  return sum + weight * (n == 1 ? g : g * g);
}

//! A_n from the running sum over sources standing for `total_weight` of area (0 for zero area).
double agd_from_sum(double sum, double total_weight, int n);

//! Divides the values of `vertices` by their minimum (all 1 when it is 0): AGD_n from A_n.
void normalize_agd(std::vector<double>& agd, std::span<const int> vertices);

//! AGD_n of every vertex (#V), normalized per connected component (faces sharing a vertex) so that
//! each component's minimum is 1. Isolated vertices (no incident face) get NaN. Sources are solved
//! in parallel (oneTBB) and accumulated in a fixed order: the result is bit-identical for any
//! number of threads. \throw ConfigError for n not in {0, 1, 2} or sources < 0; InputError for a
//! mesh without faces.
std::vector<double> average_geodesic_distance(const Mesh& mesh, const AgdOptions& options = {},
                                              const Progress& progress = {});

//! The same on a solver already built for `mesh` (options.backend and options.proxy are then ignored).
std::vector<double> average_geodesic_distance(const Mesh& mesh, const GeodesicSolver& solver,
                                              const AgdOptions& options, const Progress& progress = {});

//! Vertices whose value is greater than that of every one-ring neighbour and greater than
//! `threshold` (pass kAgdFeatureThreshold for the paper's feature tips, -infinity for all local
//! maxima), by decreasing value (ties: lower index first). Isolated vertices and NaN values are
//! never maxima. \throw InputError if agd.size() != #V.
std::vector<int> agd_local_maxima(const Mesh& mesh, const std::vector<double>& agd, double threshold);

//! The same with the mesh's connectivity already built.
std::vector<int> agd_local_maxima(const Topology& topology, const std::vector<double>& agd, double threshold);

}  // namespace fa
