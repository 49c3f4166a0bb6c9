#include "segmenters/feature_segmenter.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/close_boundaries.hpp"
#include "core/errors.hpp"
#include "core/topology.hpp"
#include "segmenters/chart_filler.hpp"
#include "segmenters/disk_cut.hpp"
#include "segmenters/genus_reduction.hpp"

namespace fa {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

FeatureSegmenterOptions FeatureSegmenterOptions::read(OptionReader& reader) {
  FeatureSegmenterOptions options;
  FeatureIdentificationOptions& features = options.features;
  reader.read("feature_threshold", features.threshold);
  reader.read("bands", features.region.bands);
  reader.read("gaussian_passes", features.region.smoothing_passes);
  reader.read("epsilon", features.region.half_width);
  reader.read("smoothing_rounds", features.smoothing_rounds);
  reader.read("min_jump", features.region.min_jump);
  reader.read("first_peak", features.region.first_peak);
  reader.read("max_feature_area", features.max_feature_area);
  reader.read("min_feature_area", features.min_feature_area);
  reader.read("min_faces", features.min_faces);
  reader.read("max_features", features.max_features);
  reader.read("min_piece_samples", features.min_piece_samples);
  reader.read("recut_features", features.recut_features);
  reader.read("alpha", options.alpha);
  reader.read("baseball", options.patches.baseball);
  reader.read("join_filled_sides", options.patches.join_filled_sides);
  reader.read("min_component_faces", options.min_component_faces);
  reader.read_choice("small_components", options.small_components,
                     {{"creases", FeatureSegmenterOptions::SmallComponents::Creases},
                      {"disk-cut", FeatureSegmenterOptions::SmallComponents::DiskCut}});
  reader.read("crease_degrees", options.creases.crease_degrees);
  reader.read("cone_degrees", options.creases.cone_degrees);
  reader.read("developable_degrees", options.creases.developable_degrees);
  reader.read("small_region_share", options.creases.small_region_share);
  reader.read("merge_cone_degrees", options.creases.merge_cone_degrees);
  reader.read_choice("man_made_charts", options.man_made_charts,
                     {{"split", FeatureSegmenterOptions::ManMadeCharts::Split},
                      {"creases", FeatureSegmenterOptions::ManMadeCharts::Creases},
                      {"paper", FeatureSegmenterOptions::ManMadeCharts::Paper}});
  reader.read("man_made_max_stretch", options.man_made_max_stretch);
  reader.read("man_made_flat_share", options.man_made.min_flat_share);
  reader.read("man_made_sharp_share", options.man_made.min_sharp_share);
  reader.read("coplanar_degrees", options.man_made.flat_degrees);
  reader.read("min_chart_faces", options.min_chart_faces);

  OptionReader agd(reader.child("agd"), reader.where() + ".agd");
  agd.read("n", options.agd.n);
  agd.read("sources", options.agd.sources);
  std::string solver = std::string(geodesic_backend_name(options.agd.backend));
  agd.read("solver", solver);
  options.agd.backend = parse_geodesic_backend(solver);
  agd.read_choice("start", options.agd.start, {{"first-vertex", AgdStart::FirstVertex}, {"seeded", AgdStart::Seeded}});
  agd.read("proxy_min_faces", options.agd.proxy.min_faces);
  agd.read("proxy_faces", options.agd.proxy.faces);
  try {
    check_proxy_geodesics_options(options.agd.proxy);
  } catch (const ConfigError& error) {
    throw ConfigError(reader.where() + ".agd: " + error.what());
  }
  if (reader.child("agd")) agd.finish();

  OptionReader filler(reader.child("filler"), reader.where() + ".filler");
  filler.read("subdivisions", options.filling.subdivisions);
  filler.read("smoothing_iterations", options.filling.smoothing_iterations);
  if (reader.child("filler")) filler.finish();
  options.seams = SeamStraighteningOptions::read(reader);

  for (const auto& [key, degrees] : {std::pair{"crease_degrees", options.creases.crease_degrees},
                                     std::pair{"cone_degrees", options.creases.cone_degrees},
                                     std::pair{"merge_cone_degrees", options.creases.merge_cone_degrees}})
    if (!(degrees > 0.0 && degrees <= 180.0))
      throw ConfigError(reader.where() + ": " + key + " must be in (0, 180] degrees; got " + std::to_string(degrees));
  if (!(options.creases.developable_degrees >= 0.0 && options.creases.developable_degrees <= 180.0))
    throw ConfigError(reader.where() + ": developable_degrees must be in [0, 180]; got " +
                      std::to_string(options.creases.developable_degrees));
  for (const auto& [key, share] : {std::pair{"small_region_share", options.creases.small_region_share},
                                    std::pair{"man_made_flat_share", options.man_made.min_flat_share},
                                    std::pair{"man_made_sharp_share", options.man_made.min_sharp_share}})
    if (!(share >= 0.0 && share <= 1.0))
      throw ConfigError(reader.where() + ": " + key + " must be in [0, 1]; got " + std::to_string(share));
  if (!(options.man_made.flat_degrees >= 0.0 && options.man_made.flat_degrees <= 180.0))
    throw ConfigError(reader.where() + ": coplanar_degrees must be in [0, 180]; got " +
                      std::to_string(options.man_made.flat_degrees));
  if (!(options.man_made_max_stretch >= 0.0) || !std::isfinite(options.man_made_max_stretch))
    throw ConfigError(reader.where() + ": man_made_max_stretch must be a number >= 0 (0: no budget); got " +
                      std::to_string(options.man_made_max_stretch));
  options.man_made.crease_degrees = options.creases.crease_degrees;
  if (features.threshold <= 1.0) throw ConfigError(reader.where() + ": feature_threshold must be > 1");
  if (features.region.bands < 3) throw ConfigError(reader.where() + ": bands must be >= 3");
  if (features.region.smoothing_passes < 0) throw ConfigError(reader.where() + ": gaussian_passes must be >= 0");
  if (!(features.region.half_width > 0.0 && features.region.half_width < 0.5))
    throw ConfigError(reader.where() + ": epsilon must be in (0, 0.5)");
  if (features.smoothing_rounds < 0) throw ConfigError(reader.where() + ": smoothing_rounds must be >= 0");
  if (features.min_piece_samples < 1) throw ConfigError(reader.where() + ": min_piece_samples must be >= 1");
  if (features.max_features < 0) throw ConfigError(reader.where() + ": max_features must be >= 0");
  if (!(options.alpha >= 1.0)) throw ConfigError(reader.where() + ": alpha must be >= 1");
  if (options.min_chart_faces < 0) throw ConfigError(reader.where() + ": min_chart_faces must be >= 0");
  features.agd = options.agd;
  features.filling = options.filling;
  options.patches.backend = options.agd.backend;
  return options;
}

std::vector<std::array<int, 2>> chart_seams(const Mesh& input, const std::vector<Chart>& charts) {
  const Topology topology = build_topology(input);
  std::vector<char> joined(topology.num_edges(), 0);
  for (const Chart& chart : charts) {
    const Topology chart_topology = build_topology(chart.mesh);
    for (int e = 0; e < chart_topology.num_edges(); ++e) {
      const std::span<const int> faces = chart_topology.edge_faces.row(e);
      if (faces.size() != 2 || chart.is_filler(faces[0]) || chart.is_filler(faces[1])) continue;
      const int a = chart.vertex_source[chart_topology.edges[e][0]];
      const int b = chart.vertex_source[chart_topology.edges[e][1]];
      if (a < 0 || b < 0) continue;
      const int input_edge = topology.find_edge(a, b);
      if (input_edge >= 0) joined[input_edge] = 1;
    }
  }
  std::vector<std::array<int, 2>> seams;
  for (int e = 0; e < topology.num_edges(); ++e)
    if (topology.edge_faces.row_size(e) == 2 && !joined[e]) seams.push_back(topology.edges[e]);
  return seams;
}

Segmentation segment_by_features(const Mesh& component, const FeatureSegmenterOptions& options,
                                 const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  Segmentation segmentation;
  nlohmann::json& diagnostics = segmentation.diagnostics;
  if (component.num_faces() == 0) throw InputError("feature segmenter: the component has no faces");
  {
    const std::vector<ComponentInfo> info = component_info(component);
    if (info.size() != 1)
      throw TopologyError("feature segmenter: expected one connected component, got " + std::to_string(info.size()));
  }

  if (component.num_faces() < options.min_component_faces) {
    std::optional<Segmentation> by_creases;
    if (options.small_components == FeatureSegmenterOptions::SmallComponents::Creases)
      by_creases = segment_by_creases(component, options.creases);
    Progress quiet;
    segmentation = by_creases ? std::move(*by_creases) : DiskCutSegmenter().segment(component, quiet);
    diagnostics["too_small_for_features"] = true;
    diagnostics["small_component_charts"] = by_creases ? "creases" : "disk-cut";
    diagnostics["charts"] = segmentation.charts.size();
    diagnostics["seconds"] = seconds_since(start);
    return segmentation;
  }

  if (options.man_made_charts != FeatureSegmenterOptions::ManMadeCharts::Paper) {
    const CreaseProfile profile = measure_crease_profile(component, build_topology(component), options.man_made);
    diagnostics["crease_profile"] = {{"flat_share", profile.flat_share},
                                     {"sharp_share", profile.sharp_share},
                                     {"man_made", profile.man_made}};
    if (profile.man_made && options.man_made_charts == FeatureSegmenterOptions::ManMadeCharts::Creases) {
      progress.report("crease charts", 0.0);
      if (std::optional<Segmentation> by_creases = segment_by_creases(component, options.creases)) {
        diagnostics["crease_charts"] = std::move(by_creases->diagnostics);
        diagnostics["man_made_charts"] = "creases";
        diagnostics["charts"] = by_creases->charts.size();
        diagnostics["seconds"] = seconds_since(start);
        by_creases->diagnostics = std::move(diagnostics);
        return std::move(*by_creases);
      }
    }
    // The paper's charts from here; a man-made component's with their distortion budget.
    if (profile.man_made) {
      segmentation.max_stretch = options.man_made_max_stretch;
      diagnostics["man_made_charts"] = "split";
    }
  }

  TrackedMesh surface = TrackedMesh::from_input(component);
  progress.report("close boundaries", 0.0);
  const std::vector<FilledHole> holes = close_boundaries(surface, options.filling);
  diagnostics["holes_closed"] = holes.size();

  std::vector<std::string> warnings;
  const int genus = component_info(surface.mesh).front().genus;
  diagnostics["genus"] = genus;
  // AGD is sampled on the surface that feature identification starts from, and the AGD of every
  // piece it cuts comes from those distance fields (PieceAgd). Genus reduction turns each handle
  // into protrusions, which only the AGD of the reduced surface shows, so a surface with handles
  // gets AGD twice: closed, for the Reeb graph, and once reduced.
  double agd_seconds = 0.0;
  if (genus > 0) {
    auto stage = std::chrono::steady_clock::now();
    const std::vector<double> agd = average_geodesic_distance(surface.mesh, options.agd, progress);
    agd_seconds += seconds_since(stage);
    stage = std::chrono::steady_clock::now();
    progress.report("genus reduction", 0.0);
    GenusReductionOptions genus_options;
    genus_options.filling = options.filling;
    genus_options.reeb.alpha = options.alpha;
    GenusReductionReport genus_report;
    surface = reduce_genus(surface, agd, genus_options, &genus_report, progress);
    int basis_loop_cycles = 0, tree_cotree_loops = 0, shortened = 0;
    for (const GenusCut& cut : genus_report.cuts) {
      basis_loop_cycles += cut.from_fronts ? 0 : 1;
      tree_cotree_loops += cut.basis_from_reeb_graph ? 0 : 1;
      shortened += cut.shortened ? 1 : 0;
    }
    diagnostics["genus_reduction"] = {{"cuts", genus_report.cuts.size()},
                                      {"alpha", genus_options.reeb.alpha},
                                      {"cycles_from_basis_loop", basis_loop_cycles},
                                      {"basis_loops_from_tree_cotree", tree_cotree_loops},
                                      {"cycles_shortened_at_meeting_point", shortened}};
    diagnostics["seconds_genus_reduction"] = seconds_since(stage);
    diagnostics["seconds_reeb_graph"] = genus_report.reeb_graph_seconds;  // part of genus reduction
  }
  auto stage = std::chrono::steady_clock::now();
  const std::unique_ptr<GeodesicSolver> solver =
      make_distance_field_solver(surface.mesh, options.agd.backend, options.agd.proxy);
  const PieceAgd samples(surface, *solver, options.agd, progress);
  diagnostics["seconds_agd"] = agd_seconds + seconds_since(stage);

  stage = std::chrono::steady_clock::now();
  FeatureIdentificationReport feature_report;
  const std::vector<FeatureRegion> regions =
      identify_features(std::move(surface), samples, options.features, feature_report, progress);
  diagnostics["feature_identification"] = feature_report.to_json();
  diagnostics["regions"] = regions.size();
  diagnostics["seconds_feature_identification"] = seconds_since(stage);

  stage = std::chrono::steady_clock::now();
  PatchCreationReport patch_report;
  FillerTrimReport filler_report;
  for (int r = 0; r < static_cast<int>(regions.size()); ++r) {
    progress.report("patch creation", static_cast<double>(r) / static_cast<double>(regions.size()));
    std::vector<Chart> charts = create_patches(regions[r], r, options.patches, patch_report);
    // Only the filler that closes holes of a chart's input faces stays (a chart of filler faces
    // only, a patch inside a filled hole, has nothing to parameterize and goes).
    for (Chart& chart : charts)
      for (Chart& trimmed : trim_chart_filler(std::move(chart), &filler_report))
        segmentation.charts.push_back(std::move(trimmed));
  }
  merge_small_charts(segmentation.charts, options.min_chart_faces, &filler_report);
  progress.report("patch creation", 1.0);
  diagnostics["patch_creation"] = patch_report.to_json();
  diagnostics["filler_trim"] = {{"filler_faces_removed", filler_report.filler_faces_removed},
                                {"charts_split", filler_report.charts_split},
                                {"charts_merged", filler_report.charts_merged}};
  diagnostics["charts"] = segmentation.charts.size();
  diagnostics["seconds_patch_creation"] = seconds_since(stage);

  if (options.seams.straighten) {
    stage = std::chrono::steady_clock::now();
    progress.report("seam straightening", 0.0);
    diagnostics["seam_straightening"] = straighten_seams(segmentation.charts, options.seams).to_json();
    diagnostics["seconds_seam_straightening"] = seconds_since(stage);
  }

  segmentation.cut_edges = chart_seams(component, segmentation.charts);
  diagnostics["cut_edges"] = segmentation.cut_edges.size();
  warnings.insert(warnings.end(), feature_report.warnings.begin(), feature_report.warnings.end());
  diagnostics["warnings"] = warnings;
  diagnostics["seconds"] = seconds_since(start);
  return segmentation;
}

}  // namespace fa
