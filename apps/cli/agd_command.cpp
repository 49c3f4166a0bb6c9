// `featureatlas agd IN -o OUT.ply`: the average geodesic distance of every vertex (paper §3.1),
// written as a per-vertex scalar `agd` with a banded colour map (the paper's Fig. 2), so a person
// can look at it; the local maxima above the feature threshold are listed on stdout.

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "apps/cli/command.hpp"
#include "core/agd.hpp"
#include "core/errors.hpp"
#include "core/ply_writer.hpp"
#include "core/validation.hpp"

namespace fa::cli {
namespace {

struct AgdCommandOptions {
  std::string input, output;
  std::string n = "2";
  int sources = AgdOptions{}.sources;
  std::string solver = "fast-marching";
  int bands = 8;
  double threshold = kAgdFeatureThreshold;
  bool ascii = false;
};

int parse_exponent(const std::string& text) {
  if (text == "1") return 1;
  if (text == "2") return 2;
  if (text == "inf" || text == "infinity" || text == "0") return 0;
  throw ConfigError("--n must be 1, 2 or inf, got '" + text + "'");
}

void run(const AgdCommandOptions& o) {
  AgdOptions options;
  options.n = parse_exponent(o.n);
  options.sources = o.sources;
  options.backend = parse_geodesic_backend(o.solver);
  const Mesh mesh = load_mesh(o.input).mesh;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<double> agd = average_geodesic_distance(mesh, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_ply(o.output, mesh, {{"agd", agd}}, repeating_band_colors(agd, o.bands), {.binary = !o.ascii});

  double highest = -std::numeric_limits<double>::infinity();
  for (const double a : agd)
    if (std::isfinite(a)) highest = std::max(highest, a);
  const std::vector<int> maxima = agd_local_maxima(mesh, agd, -std::numeric_limits<double>::infinity());
  const std::vector<int> features = agd_local_maxima(mesh, agd, o.threshold);
  std::cout << o.input << ": " << mesh.num_vertices() << " vertices, " << mesh.num_faces() << " faces; AGD_"
            << (options.n == 0 ? std::string("inf") : std::to_string(options.n)) << " by "
            << geodesic_backend_name(options.backend) << " in " << seconds << " s; max " << highest << "; "
            << maxima.size() << " local maxima, " << features.size() << " above " << o.threshold;
  for (const int v : features) std::cout << (v == features.front() ? ": " : ", ") << v << " (" << agd[v] << ")";
  std::cout << "\nwrote " << o.output << "\n";
}

const CommandRegistrar registrar([](CLI::App& program) {
  auto options = std::make_shared<AgdCommandOptions>();
  Command command;
  command.app = program.add_subcommand("agd", "Average geodesic distance of every vertex, written as a coloured PLY");
  command.app->add_option("input", options->input, "mesh file (obj, off, ply, stl)")->required();
  command.app->add_option("-o,--output", options->output, "output PLY file")->required();
  command.app->add_option("--n", options->n, "exponent of AGD_n: 1, 2 or inf")->capture_default_str();
  command.app->add_option("--sources", options->sources, "sources per component (0: every vertex)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command.app->add_option("--solver", options->solver, "geodesic backend")
      ->capture_default_str()
      ->check(CLI::IsMember({"fast-marching", "heat"}));
  command.app->add_option("--bands", options->bands, "colour bands between the minimum and the maximum")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command.app->add_option("--threshold", options->threshold, "AGD value above which a local maximum is a feature tip")
      ->capture_default_str();
  command.app->add_flag("--ascii", options->ascii, "write ASCII PLY instead of binary");
  command.run = [options] { run(*options); };
  return command;
});

}  // namespace
}  // namespace fa::cli
