// `featureatlas segment IN -o OUT.ply [--regions] [--png OUT.png]`: runs only the configured
// segmenter and writes the input mesh (every input face, in input order) coloured by chart (or by
// feature region), so that a person can look at the segmentation.

#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "apps/cli/command.hpp"
#include "apps/pipeline/chart_budget.hpp"
#include "apps/pipeline/default_config.hpp"
#include "apps/pipeline/restore_faces.hpp"
#include "apps/pipeline/segment_mesh.hpp"
#include "apps/pipeline/segmentation_pictures.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/options.hpp"
#include "core/validation.hpp"
#include "segmenters/segmenter.hpp"

namespace fa::cli {
namespace {

struct SegmentArguments {
  std::string input;
  std::string output;
  std::string picture;
  std::string config_file;
  std::vector<std::string> overrides;
  std::string report_file;
  std::string segmenter = "feature";
  bool regions = false;
};

void run_segment(const SegmentArguments& arguments) {
  const std::string config_name = arguments.config_file.empty() ? std::string(kDefaultConfigName) : arguments.config_file;
  YAML::Node config;
  try {
    config = arguments.config_file.empty() ? YAML::Load(std::string(kDefaultConfigYaml))
                                           : load_yaml_file(arguments.config_file);
  } catch (const YAML::Exception& e) {
    throw ConfigError(config_name + ": " + e.what());
  }
  for (const std::string& assignment : arguments.overrides) apply_override(config, assignment);
  // The configuration's segmenter section when it names the requested segmenter, else its defaults.
  YAML::Node section = config["segmenter"];
  const bool named = section && ((section.IsScalar() && section.as<std::string>() == arguments.segmenter) ||
                                 (section.IsMap() && section["name"] &&
                                  section["name"].as<std::string>() == arguments.segmenter));
  if (!named) section = YAML::Load("{name: " + arguments.segmenter + "}");
  std::unique_ptr<Segmenter> segmenter;
  try {
    // The budgets need unfolded charts: segment shows the segmenter's charts before them.
    segmenter = SegmenterRegistry::instance().create(read_segmenter_section(section).segmenter, "segmenter");
  } catch (const ConfigError& e) {
    throw ConfigError(config_name + ": " + e.what());
  }

  const ValidatedMesh input = load_mesh(arguments.input);
  Progress progress;
  // The configuration's seed, as unwrap takes it without --seed: the same charts as its atlas.
  std::uint64_t seed = 1;
  try {
    if (config["seed"]) seed = config["seed"].as<std::uint64_t>();
  } catch (const YAML::Exception&) {
    throw ConfigError(config_name + ": seed must be a non-negative integer");
  }
  const MeshSegmentation segmentation = segment_mesh(input.mesh, *segmenter, arguments.input, seed, progress);
  const nlohmann::json report = {{"input", arguments.input},
                                 {"segmenter", segmenter->name()},
                                 {"components", segmentation.diagnostics},
                                 {"charts", segmentation.charts},
                                 {"regions", segmentation.regions}};

  // Every input face in the PLY, in input order, as in unwrap's atlas: the faces validation set
  // aside go back by the same rule (restore_faces.hpp), with the label of the face they join. The
  // labels ride as charts; segment has no UVs, so every face points at one UV nobody reads.
  Atlas labelled;
  labelled.mesh = input.mesh;
  labelled.input_face = input.face_source;
  labelled.face_chart = arguments.regions ? segmentation.face_region : segmentation.face_chart;
  labelled.uv.assign(1, Vec2::Zero());
  labelled.uv_faces.assign(input.mesh.faces.size(), Face{0, 0, 0});
  restore_dropped_faces(input, labelled);
  write_labelled_ply(labelled.mesh, labelled.face_chart, arguments.output);
  if (!arguments.picture.empty()) write_labelled_views_png(labelled.mesh, labelled.face_chart, arguments.picture);
  if (!arguments.report_file.empty()) write_file_atomically(arguments.report_file, report.dump(2) + "\n");
  if (!global_options().quiet)
    std::cerr << "featureatlas: " << arguments.output << ": " << segmentation.charts << " charts, "
              << segmentation.regions << " feature regions, " << segmentation.components << " components\n";
}

const CommandRegistrar registrar([](CLI::App& program) {
  static SegmentArguments arguments;
  Command command;
  CLI::App* app = program.add_subcommand("segment", "Segment a mesh into charts and write it coloured by chart");
  app->add_option("input", arguments.input, "input mesh file")->required();
  app->add_option("-o,--output", arguments.output, "output PLY with a colour per chart (per region with --regions)")
      ->required();
  app->add_flag("--regions", arguments.regions, "colour by feature region instead of by chart");
  app->add_option("--segmenter", arguments.segmenter,
                  "segmenter to run (default feature; its parameters come from the configuration when it names it)");
  app->add_option("--png", arguments.picture, "also write a PNG of five orthographic views");
  app->add_option("--config", arguments.config_file, "YAML configuration (default: the built-in configs/paper.yaml)");
  app->add_option("--set", arguments.overrides, "override one configuration key: section.key=value (repeatable)")
      ->take_all();
  app->add_option("--report", arguments.report_file, "write the segmentation diagnostics (JSON) to this file");
  command.app = app;
  command.run = [] { run_segment(arguments); };
  return command;
});

}  // namespace
}  // namespace fa::cli
