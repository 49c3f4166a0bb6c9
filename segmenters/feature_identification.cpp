#include "segmenters/feature_identification.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>

#include "core/close_boundaries.hpp"
#include "core/cut_mesh.hpp"
#include "core/errors.hpp"
#include "core/mesh_paths.hpp"
#include "core/tracked_submesh.hpp"
#include "segmenters/separating_cycle.hpp"

namespace fa {
namespace {

std::vector<char> cycle_edge_flags(const Topology& topology, const std::vector<int>& cycle) {
  std::vector<char> flags(topology.num_edges(), 0);
  for (size_t i = 0; i < cycle.size(); ++i) {
    const int e = topology.find_edge(cycle[i], cycle[(i + 1) % cycle.size()]);
    if (e >= 0) flags[e] = 1;
  }
  return flags;
}

bool is_simple_cycle(const Topology& topology, const std::vector<int>& cycle) {
  if (cycle.size() < 3) return false;
  std::vector<int> sorted = cycle;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
  for (size_t i = 0; i < cycle.size(); ++i)
    if (topology.find_edge(cycle[i], cycle[(i + 1) % cycle.size()]) < 0) return false;
  return true;
}

// What examining one tip gave: a cut (its cycle and the faces of both sides) or why not.
struct TipOutcome {
  enum class Kind { NoJump, NoCycle, NotSeparating, TooLarge, TooSmall, Cut };
  Kind kind = Kind::NoJump;
  std::string failure;  // the search's reason, for NoCycle
  int smoothing_skipped = 0;
  std::vector<int> gamma;
  std::vector<char> gamma_edges;          // #E of the piece: the edges of gamma
  std::array<std::vector<int>, 2> faces;  // [0] the feature (tip side), [1] the rest
};

// A connected closed surface of manifold edges with chi = 2 is a topological sphere, on which every
// simple cycle has two connected sides (Jordan), so a tip's rest side need not be grown to know it.
bool is_sphere(const Mesh& mesh, const Topology& topology) {
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.edge_faces.row_size(e) != 2) return false;
  int vertices = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) vertices += topology.vertex_faces.row_size(v) > 0;
  if (vertices - topology.num_edges() + mesh.num_faces() != 2) return false;
  const std::vector<char> unblocked(topology.num_edges(), 0);
  return static_cast<int>(grow_faces(topology, 0, unblocked).size()) == mesh.num_faces();
}

}  // namespace

nlohmann::json FeatureIdentificationReport::to_json() const {
  return {{"cuts", cuts},
          {"tips_examined", tips_examined},
          {"rejected_no_jump", rejected_no_jump},
          {"rejected_too_large", rejected_too_large},
          {"rejected_too_small", rejected_too_small},
          {"no_cycle", no_cycle},
          {"smoothing_skipped", smoothing_skipped},
          {"warnings", warnings}};
}

std::vector<int> shorten_separating_cycle(const Mesh& mesh, const Topology& topology, int tip,
                                          const std::vector<int>& rho, const std::vector<double>& distance) {
  const int n = static_cast<int>(rho.size());
  if (n < 4 || topology.vertex_faces.row_size(tip) == 0) return {};
  const std::vector<char> rho_edges = cycle_edge_flags(topology, rho);
  const std::vector<int> side = grow_faces(topology, topology.vertex_faces.row(tip)[0], rho_edges);
  std::vector<char> side_flags(mesh.num_faces(), 0);
  for (int f : side) side_flags[f] = 1;

  // t1 nearest the tip; t2 nearest among the vertices a quarter of the loop or more away.
  std::vector<double> along(n + 1, 0.0);
  for (int i = 0; i < n; ++i)
    along[i + 1] = along[i] + (mesh.positions[rho[(i + 1) % n]] - mesh.positions[rho[i]]).norm();
  const double length = along[n];
  int i1 = 0;
  for (int i = 1; i < n; ++i)
    if (distance[rho[i]] < distance[rho[i1]]) i1 = i;
  int i2 = -1;
  for (int i = 0; i < n; ++i) {
    const double apart = std::abs(along[i] - along[i1]);
    if (std::min(apart, length - apart) < 0.25 * length) continue;
    if (i2 < 0 || distance[rho[i]] < distance[rho[i2]]) i2 = i;
  }
  if (i2 < 0) return {};
  const int t1 = rho[i1], t2 = rho[i2];

  EdgePathOptions inside;
  inside.allowed_faces = side_flags;
  const int ends[] = {t1, t2};
  inside.wanted = ends;
  const EdgePaths from_tip = shortest_edge_paths(mesh, topology, std::vector<int>{tip}, inside);
  const std::vector<int> path1 = extract_edge_path(from_tip, t1);
  const std::vector<int> path2 = extract_edge_path(from_tip, t2);
  if (path1.size() < 2 || path2.size() < 2) return {};
  size_t common = 0;
  while (common < path1.size() && common < path2.size() && path1[common] == path2[common]) ++common;
  // The dividing path t1 -> branch -> t2 must run through the side's interior.
  std::vector<char> on_rho(mesh.num_vertices(), 0);
  for (int v : rho) on_rho[v] = 1;
  std::vector<int> dividing(path1.rbegin(), path1.rend() - static_cast<long>(common - 1));
  dividing.insert(dividing.end(), path2.begin() + static_cast<long>(common), path2.end());
  if (dividing.size() < 3) return {};
  for (size_t i = 1; i + 1 < dividing.size(); ++i)
    if (on_rho[dividing[i]]) return {};

  std::vector<char> blocked = rho_edges;
  for (size_t i = 0; i + 1 < dividing.size(); ++i) blocked[topology.find_edge(dividing[i], dividing[i + 1])] = 1;
  std::vector<int> part(mesh.num_faces(), -1);
  int parts = 0;
  for (int f : side) {
    if (part[f] >= 0) continue;
    if (parts == 2) return {};
    for (int g : grow_faces(topology, f, blocked)) part[g] = parts;
    ++parts;
  }
  if (parts != 2) return {};

  // Neither half path may touch the tip paths except at t1 and t2, so the two are disjoint.
  std::vector<char> vertex_allowed(mesh.num_vertices(), 1);
  for (int v : path1) vertex_allowed[v] = 0;
  for (int v : path2) vertex_allowed[v] = 0;
  vertex_allowed[t1] = vertex_allowed[t2] = 1;
  std::array<std::vector<int>, 2> halves;
  for (int i = 0; i < 2; ++i) {
    std::vector<char> faces(mesh.num_faces(), 0);
    for (int f : side)
      if (part[f] == i) faces[f] = 1;
    EdgePathOptions restricted;
    restricted.allowed_faces = faces;
    restricted.allowed_vertices = vertex_allowed;
    halves[i] = shortest_edge_path(mesh, topology, t1, t2, restricted);
    if (halves[i].size() < 2) return {};
  }
  std::vector<int> gamma = halves[0];
  gamma.insert(gamma.end(), halves[1].rbegin() + 1, halves[1].rend() - 1);
  if (!is_simple_cycle(topology, gamma)) return {};
  return gamma;
}

SeparatingCycleSearch find_separating_cycle(const Mesh& mesh, const Topology& topology,
                                            const std::vector<double>& agd, const std::vector<double>& distance,
                                            int tip, const FeatureIdentificationOptions& options) {
  SeparatingCycleSearch search;
  const std::vector<double> f = normalized_distances(mesh, distance);
  double tip_ring = 0.0;  // the largest f on the tip's faces
  for (int face : topology.vertex_faces.row(tip))
    for (int v : mesh.faces[face]) tip_ring = std::max(tip_ring, f[v]);
  search.level = find_separating_level(mesh, f, options.region, tip_ring);
  if (search.level.band < 0) {
    search.failure = "no jump";
    return search;
  }
  search.region = separating_region_faces(mesh, f, search.level.level, options.region.half_width);
  const std::vector<int> skeleton = collapse_to_skeleton(topology, search.region, agd);
  search.skeleton_loops = static_cast<int>(skeleton_loops(topology, skeleton).size());
  search.rho = choose_separating_cycle(mesh, topology, tip, skeleton, agd, &search.inner_loops);
  if (search.rho.empty()) {
    search.failure = "no separating loop";
    return search;
  }
  std::vector<int> gamma = search.rho;
  for (int round = 0; round < options.smoothing_rounds; ++round) {
    std::vector<int> shorter = shorten_separating_cycle(mesh, topology, tip, gamma, distance);
    if (shorter.empty()) {
      ++search.smoothing_skipped;
      continue;
    }
    gamma = std::move(shorter);
  }
  if (!is_simple_cycle(topology, gamma)) {
    search.failure = "cycle not simple";
    return search;
  }
  search.gamma = std::move(gamma);
  return search;
}

namespace {

// The distance field from `tip`, its separating cycle and the two sides the cycle would cut the
// piece into; reads the piece only, so several tips can be examined at once.
TipOutcome examine_tip(const Mesh& mesh, const Topology& topology, const GeodesicSolver& solver,
                       const std::vector<double>& agd, int tip, double total_area, double whole_area,
                       bool sphere, const FeatureIdentificationOptions& options) {
  TipOutcome outcome;
  const std::vector<double> distance = solver.distances(std::vector<int>{tip});
  SeparatingCycleSearch search = find_separating_cycle(mesh, topology, agd, distance, tip, options);
  outcome.smoothing_skipped = search.smoothing_skipped;
  if (search.failure == "no jump") return outcome;
  if (!search.failure.empty()) {
    outcome.kind = TipOutcome::Kind::NoCycle;
    outcome.failure = std::move(search.failure);
    return outcome;
  }
  // The sides of gamma, before cutting: the faces reached from the tip without crossing it
  // (the tip is not on gamma) and the rest, which must be connected as well.
  outcome.gamma_edges = cycle_edge_flags(topology, search.gamma);
  const std::vector<char>& gamma_edges = outcome.gamma_edges;
  std::array<std::vector<int>, 2>& faces = outcome.faces;
  faces[0] = grow_faces(topology, topology.vertex_faces.row(tip)[0], gamma_edges);
  std::vector<char> feature_side(mesh.num_faces(), 0);
  double feature_area = 0.0;
  for (int f : faces[0]) {
    feature_side[f] = 1;
    feature_area += face_area(mesh, f);
  }
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (!feature_side[f]) faces[1].push_back(f);
  if (faces[1].empty() || (!sphere && grow_faces(topology, faces[1][0], gamma_edges).size() != faces[1].size()))
    outcome.kind = TipOutcome::Kind::NotSeparating;
  else if (feature_area > options.max_feature_area * total_area)
    outcome.kind = TipOutcome::Kind::TooLarge;
  else if (static_cast<int>(std::min(faces[0].size(), faces[1].size())) < options.min_faces ||
           feature_area < options.min_feature_area * whole_area)
    outcome.kind = TipOutcome::Kind::TooSmall;
  else
    outcome.kind = TipOutcome::Kind::Cut;
  outcome.gamma = std::move(search.gamma);
  return outcome;
}

}  // namespace

std::vector<FeatureRegion> identify_features(TrackedMesh surface, const FeatureIdentificationOptions& options,
                                             FeatureIdentificationReport& report, const Progress& progress) {
  if (surface.mesh.num_faces() == 0) throw TopologyError("feature identification: the surface has no faces");
  const std::unique_ptr<GeodesicSolver> solver =
      make_distance_field_solver(surface.mesh, options.agd.backend, options.agd.proxy);
  const PieceAgd samples(surface, *solver, options.agd);
  return identify_features(std::move(surface), samples, options, report, progress);
}

std::vector<FeatureRegion> identify_features(TrackedMesh surface, const PieceAgd& samples,
                                             const FeatureIdentificationOptions& options,
                                             FeatureIdentificationReport& report, const Progress& progress) {
  {
    const std::vector<ComponentInfo> info = component_info(surface.mesh);
    if (info.size() != 1 || !info[0].closed())
      throw TopologyError("feature identification: the surface must be one closed connected component");
  }
  struct Pending {
    TrackedMesh surface;
    int tip_source = -1;
    bool cut_off = false;  // a feature cut off an earlier surface
  };
  const double whole_area = surface_area(surface.mesh);
  std::deque<Pending> work;
  work.push_back({std::move(surface), -1});
  std::vector<FeatureRegion> done;
  bool warned_bound = false;
  while (!work.empty()) {
    Pending piece = std::move(work.front());
    work.pop_front();
    progress.report("feature identification",
                    static_cast<double>(done.size()) / static_cast<double>(done.size() + work.size() + 1));
    const Mesh& mesh = piece.surface.mesh;
    // A piece whose tips will be searched needs its topology and a solver whatever its AGD is, so
    // they are built while the AGD is evaluated; the others build them only for the fallback AGD.
    const bool searched = (!piece.cut_off || options.recut_features) && report.cuts < options.max_features;
    std::optional<Topology> topology_of_piece;
    std::unique_ptr<GeodesicSolver> solver;
    const auto make_solver = [&] {
      topology_of_piece = build_topology(mesh);
      solver = make_geodesic_solver(mesh, *topology_of_piece, options.agd.backend);
    };
    std::vector<double> agd;
    const auto sample = [&] {
      agd = samples.piece_agd(piece.surface, std::min(options.min_piece_samples, samples.num_samples()));
    };
    if (searched)
      tbb::parallel_invoke(sample, make_solver);
    else
      sample();
    const bool own_agd = agd.empty();
    if (own_agd) {
      if (!solver) make_solver();
      AgdOptions own = options.agd;
      own.sources = options.min_piece_samples;
      agd = average_geodesic_distance(mesh, *solver, own);
    }
    if (piece.cut_off && !options.recut_features) {
      done.push_back({std::move(piece.surface), std::move(agd), piece.tip_source});
      continue;
    }
    if (report.cuts >= options.max_features) {
      if (!warned_bound)
        report.warnings.push_back("feature identification stopped after max_features = " +
                                  std::to_string(options.max_features) + " cuts");
      warned_bound = true;
      done.push_back({std::move(piece.surface), std::move(agd), piece.tip_source});
      continue;
    }
    const Topology& topology = *topology_of_piece;
    std::vector<int> tips = agd_local_maxima(topology, agd, options.threshold);
    if (!own_agd) {  // AGD from the samples (not the piece's own): only their field's own vertices
      const std::vector<char> candidates = samples.tip_candidates(piece.surface);
      std::erase_if(tips, [&](int tip) { return !candidates[tip]; });
    }
    if (tips.empty()) {
      done.push_back({std::move(piece.surface), std::move(agd), piece.tip_source});
      continue;
    }
    const double total_area = surface_area(mesh);
    const bool sphere = is_sphere(mesh, topology);
    bool was_cut = false;
    // Tips are tried in order until one gives a cut, as many at once as there are threads: the
    // search of one body is the only work then, and the examinations beside the first, wasted when
    // it cuts, cost CPU rather than time (with the sphere rule of examine_tip, dragon_100k's segment
    // stage took 0.93 times the wall time of examining the first alone). The outcomes are taken in
    // order, so the cut, the counts and the warnings are those of one tip after the other whatever
    // the thread count.
    const size_t batch = static_cast<size_t>(std::max(1, tbb::this_task_arena::max_concurrency()));
    for (size_t first = 0; first < tips.size() && !was_cut; first += batch) {
      std::vector<TipOutcome> outcomes(std::min(batch, tips.size() - first));
      tbb::parallel_for(size_t{0}, outcomes.size(), [&](size_t i) {
        outcomes[i] = examine_tip(mesh, topology, *solver, agd, tips[first + i], total_area, whole_area, sphere,
                                   options);
      });
      for (size_t i = 0; i < outcomes.size() && !was_cut; ++i) {
        const int tip = tips[first + i];
        TipOutcome& outcome = outcomes[i];
        ++report.tips_examined;
        report.smoothing_skipped += outcome.smoothing_skipped;
        switch (outcome.kind) {
          case TipOutcome::Kind::NoJump:
            ++report.rejected_no_jump;
            break;
          case TipOutcome::Kind::NoCycle:
            ++report.no_cycle;
            report.warnings.push_back("tip at input vertex " + std::to_string(piece.surface.vertex_source[tip]) +
                                      " (AGD " + std::to_string(agd[tip]) + ") left uncut: " + outcome.failure);
            break;
          case TipOutcome::Kind::NotSeparating:
            ++report.no_cycle;
            report.warnings.push_back("tip at input vertex " + std::to_string(piece.surface.vertex_source[tip]) +
                                      " left uncut: its cycle does not separate the surface in two");
            break;
          case TipOutcome::Kind::TooLarge:
            ++report.rejected_too_large;
            break;
          case TipOutcome::Kind::TooSmall:
            ++report.rejected_too_small;
            break;
          case TipOutcome::Kind::Cut: {
            // Cutting keeps the faces and their order, so the sides are the same face lists.
            const CutResult cut = cut_along_cycle(piece.surface, topology, outcome.gamma);
            std::array<TrackedMesh, 2> parts{extract_tracked_submesh(cut.mesh, outcome.faces[0]),
                                             extract_tracked_submesh(cut.mesh, outcome.faces[1])};
            for (int i = 0; i < 2; ++i)
              close_boundaries(
                  parts[i], cut_side_boundary_loops(parts[i].mesh, outcome.faces[i], topology, outcome.gamma_edges),
                  options.filling);
            ++report.cuts;
            work.push_back({std::move(parts[1]), piece.tip_source, piece.cut_off});
            work.push_back({std::move(parts[0]), piece.surface.vertex_source[tip], true});
            was_cut = true;
            break;
          }
        }
      }
    }
    if (!was_cut) done.push_back({std::move(piece.surface), std::move(agd), piece.tip_source});
  }
  progress.report("feature identification", 1.0);
  return done;
}

}  // namespace fa
