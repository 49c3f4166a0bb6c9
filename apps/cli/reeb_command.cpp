// `featureatlas reeb IN -o DIR [--cuts]`: the embedded Reeb graph of AGD (§3.2) and, with --cuts,
// the genus-reduction cycles (§3.4), written for a person to look at: DIR/reeb.json (critical
// points by kind and position, arcs with their paths, cuts), DIR/reeb_graph.ply (critical points
// coloured by kind and the arc paths as edges) and DIR/cuts.ply (the cut cycles).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/cli/command.hpp"
#include "apps/pipeline/wall_clock.hpp"
#include "core/agd.hpp"
#include "core/atomic_file.hpp"
#include "core/close_boundaries.hpp"
#include "core/errors.hpp"
#include "core/reeb_graph.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "segmenters/genus_reduction.hpp"

namespace fa::cli {
namespace {

struct ReebCommandOptions {
  std::string input;
  std::string output;
  bool cuts = false;
  double alpha = ReebGraphOptions{}.alpha;
  int agd_sources = AgdOptions{}.sources;
};

// Points and edges, each point with a colour: an ascii PLY any viewer opens.
class PointsAndEdges {
 public:
  int add_point(const Vec3& p, std::array<int, 3> colour) {
    points_.push_back({p, colour});
    return static_cast<int>(points_.size()) - 1;
  }
  void add_polyline(const std::vector<Vec3>& points, std::array<int, 3> colour, bool closed) {
    int first = -1, previous = -1;
    for (const Vec3& p : points) {
      const int index = add_point(p, colour);
      if (previous >= 0) edges_.push_back({previous, index});
      if (first < 0) first = index;
      previous = index;
    }
    if (closed && points.size() > 2) edges_.push_back({previous, first});
  }
  void write(const std::filesystem::path& path) const {
    std::ostringstream out;
    out << "ply\nformat ascii 1.0\nelement vertex " << points_.size()
        << "\nproperty double x\nproperty double y\nproperty double z\n"
           "property uchar red\nproperty uchar green\nproperty uchar blue\nelement edge "
        << edges_.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
    out.precision(17);
    for (const auto& [p, c] : points_)
      out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
    for (const auto& [a, b] : edges_) out << a << ' ' << b << '\n';
    write_file_atomically(path.string(), out.str());
  }

 private:
  std::vector<std::pair<Vec3, std::array<int, 3>>> points_;
  std::vector<std::array<int, 2>> edges_;
};

// The paper's colours (Fig. 2, 4): red maxima, light blue minimum, blue splitting saddles, green
// merging saddles; yellow paths.
std::array<int, 3> kind_colour(CriticalKind kind) {
  switch (kind) {
    case CriticalKind::Minimum: return {120, 200, 255};
    case CriticalKind::Maximum: return {255, 0, 0};
    case CriticalKind::SplittingSaddle: return {0, 0, 255};
    case CriticalKind::MergingSaddle: return {0, 200, 0};
    case CriticalKind::Regular: break;
  }
  return {128, 128, 128};
}

nlohmann::json point_json(const Vec3& p) { return {p.x(), p.y(), p.z()}; }
nlohmann::json polyline_json(const std::vector<Vec3>& points) {
  nlohmann::json list = nlohmann::json::array();
  for (const Vec3& p : points) list.push_back(point_json(p));
  return list;
}

void run(const ReebCommandOptions& options) {
  const ValidatedMesh loaded = load_mesh(options.input);
  TrackedMesh tracked = TrackedMesh::from_input(loaded.mesh);
  const std::vector<FilledHole> holes = close_boundaries(tracked);

  auto start = Clock::now();
  AgdOptions agd_options;
  agd_options.sources = options.agd_sources;
  const std::vector<double> agd = average_geodesic_distance(tracked.mesh, agd_options);
  const double agd_seconds = seconds_since(start);

  start = Clock::now();
  ReebGraphOptions reeb_options;
  reeb_options.alpha = options.alpha;
  const ReebGraph graph = build_reeb_graph(tracked.mesh, agd, reeb_options);
  const double reeb_seconds = seconds_since(start);

  nlohmann::json report;
  report["input"] = options.input;
  report["faces"] = loaded.mesh.num_faces();
  report["filled_holes"] = holes.size();
  report["alpha"] = options.alpha;
  report["agd_sources"] = options.agd_sources;
  report["repairs"] = loaded.report.to_json();
  nlohmann::json components = nlohmann::json::array();
  for (const ComponentInfo& c : component_info(tracked.mesh)) components.push_back({{"faces", c.faces}, {"genus", c.genus}});
  report["components"] = components;
  report["counts"] = {{"minimum", graph.count(CriticalKind::Minimum)},
                      {"maximum", graph.count(CriticalKind::Maximum)},
                      {"splitting_saddle", graph.count(CriticalKind::SplittingSaddle)},
                      {"merging_saddle", graph.count(CriticalKind::MergingSaddle)}};
  report["filtered_splits"] = graph.filtered_splits;

  PointsAndEdges graph_ply;
  nlohmann::json nodes = nlohmann::json::array();
  for (const ReebNode& node : graph.nodes) {
    nodes.push_back({{"kind", critical_kind_name(node.kind)},
                     {"position", point_json(node.position)},
                     {"face", tracked.face_source[node.face]},
                     {"component", node.component}});
    graph_ply.add_point(node.position, kind_colour(node.kind));
  }
  report["critical_points"] = nodes;
  nlohmann::json arcs = nlohmann::json::array();
  for (const ReebArc& arc : graph.arcs) {
    std::vector<Vec3> path;
    for (int v : arc.path) path.push_back(tracked.mesh.positions[v]);
    graph_ply.add_polyline(path, {255, 220, 0}, false);
    arcs.push_back({{"parent", arc.parent},
                    {"child", arc.child},
                    {"length", arc.length},
                    {"path_in_region", arc.path_in_region},
                    {"path", polyline_json(path)}});
  }
  report["arcs"] = arcs;

  const std::filesystem::path directory(options.output);
  std::filesystem::create_directories(directory);
  graph_ply.write(directory / "reeb_graph.ply");

  nlohmann::json timing = {{"agd_seconds", agd_seconds}, {"reeb_graph_seconds", reeb_seconds}};
  if (options.cuts) {
    start = Clock::now();
    GenusReductionOptions reduction;
    reduction.reeb = reeb_options;
    GenusReductionReport cuts;
    reduce_genus(tracked, agd, reduction, &cuts);
    timing["genus_reduction_seconds"] = seconds_since(start);
    PointsAndEdges cuts_ply;
    nlohmann::json list = nlohmann::json::array();
    double total = 0.0;
    for (const GenusCut& cut : cuts.cuts) {
      cuts_ply.add_polyline(cut.cycle, {255, 0, 0}, true);
      total += cut.length;
      list.push_back({{"component", cut.component},
                      {"length", cut.length},
                      {"from_fronts", cut.from_fronts},
                      {"basis_from_reeb_graph", cut.basis_from_reeb_graph},
                      {"shortened", cut.shortened},
                      {"merging_saddle", point_json(cut.merging_saddle)},
                      {"splitting_saddle", point_json(cut.splitting_saddle)},
                      {"meeting_point", point_json(cut.meeting_point)},
                      {"cycle", polyline_json(cut.cycle)},
                      {"basis_loop", polyline_json(cut.basis_loop)}});
    }
    report["cuts"] = list;
    report["total_cut_length"] = total;
    report["total_cut_length_over_sqrt_area"] = total / std::sqrt(surface_area(loaded.mesh));
    cuts_ply.write(directory / "cuts.ply");
  }
  report["timing"] = timing;
  write_file_atomically((directory / "reeb.json").string(), report.dump(1) + "\n");
  if (!global_options().quiet)
    std::cerr << "reeb: " << graph.nodes.size() << " critical points, " << graph.arcs.size() << " arcs"
              << (options.cuts ? ", " + std::to_string(report["cuts"].size()) + " cuts" : std::string()) << " → "
              << directory.string() << "\n";
}

const CommandRegistrar registrar([](CLI::App& program) {
  auto options = std::make_shared<ReebCommandOptions>();
  Command command;
  command.app = program.add_subcommand("reeb", "Embedded Reeb graph of AGD (critical points, arcs) and genus-reduction cuts");
  command.app->add_option("input", options->input, "mesh file (obj, off, ply, stl)")->required();
  command.app->add_option("-o,--output", options->output, "output directory (reeb.json, reeb_graph.ply, cuts.ply)")
      ->required();
  command.app->add_flag("--cuts", options->cuts, "also compute the genus-reduction cycles");
  command.app->add_option("--alpha", options->alpha, "Reeb filter constant of eq. 8 (1: no filtering)")
      ->check(CLI::Range(1.0, 10.0));
  command.app->add_option("--agd-sources", options->agd_sources, "AGD sample sources (0: every vertex)")
      ->check(CLI::NonNegativeNumber);
  command.run = [options] { run(*options); };
  return command;
});

}  // namespace
}  // namespace fa::cli
