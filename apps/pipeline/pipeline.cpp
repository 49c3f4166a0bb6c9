#include "apps/pipeline/pipeline.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "apps/pipeline/builtin.hpp"
#include "apps/pipeline/chart_budget.hpp"
#include "apps/pipeline/gltf_writer.hpp"
#include "apps/pipeline/image_quality.hpp"
#include "apps/pipeline/memory_budget.hpp"
#include "apps/pipeline/obj_attributes.hpp"
#include "apps/pipeline/restore_faces.hpp"
#include "apps/pipeline/run_seeds.hpp"
#include "apps/pipeline/unfold_charts.hpp"
#include "apps/pipeline/wall_clock.hpp"
#include "core/allocator.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/options.hpp"
#include "core/topology.hpp"
#include "core/validation.hpp"
#include "metrics/atlas_stats.hpp"
#include "metrics/seam_length.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/optimize/serial_blas.hpp"
#include "solvers/pack/chart_slicing.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/parameterizer.hpp"

namespace fa {
namespace {

// The `quality` section: which stretch metrics to summarize, and the image-based error.
struct QualityOptions {
  StretchStatsOptions stretch;
  ImageQualityOptions image;
};

QualityOptions read_quality_options(const YAML::Node& node) {
  QualityOptions options;
  OptionReader reader(node ? node : YAML::Node(YAML::NodeType::Map), "quality");
  reader.read("stretch_metrics", options.stretch.metrics);
  YAML::Node image = reader.child("image_error");
  OptionReader image_reader(image ? image : YAML::Node(YAML::NodeType::Map), "quality.image_error");
  options.image = read_image_quality_options(image_reader);
  image_reader.finish();
  reader.finish();
  return options;
}

// Every stage built from the configuration, so that a bad configuration fails before any work.
struct ConfiguredStages {
  std::unique_ptr<Segmenter> segmenter;
  std::unique_ptr<Parameterizer> parameterizer;
  std::unique_ptr<Packer> packer;
  QualityOptions quality;
  ChartBudgetOptions budget;  //!< the budget keys of the segmenter section (chart_budget.hpp)
  ChartSlicingOptions slicing;  //!< the slice keys of the packer section (chart_slicing.hpp)
};

ConfiguredStages configure_stages(const YAML::Node& config) {
  register_builtin_plugins();
  if (!config || !config.IsMap()) throw ConfigError("the configuration is not a YAML map");
  {
    OptionReader root(config, "configuration");
    for (const char* key : {"seed", "segmenter", "parameterizer", "packer", "quality"}) root.accept(key);
    root.finish();
  }
  ConfiguredStages stages;
  const SegmenterSection segmenter = read_segmenter_section(config["segmenter"]);
  stages.segmenter = SegmenterRegistry::instance().create(segmenter.segmenter, "segmenter");
  stages.budget = segmenter.budget;
  stages.parameterizer = ParameterizerRegistry::instance().create(config["parameterizer"], "parameterizer");
  YAML::Node packer = config["packer"];
  stages.slicing = take_chart_slicing_options(packer);
  stages.packer = PackerRegistry::instance().create(packer, "packer");
  stages.quality = read_quality_options(config["quality"]);
  return stages;
}

// The input: a file to read, or polygons a caller made.
struct InputSource {
  std::string path;                   //!< names the mesh in messages and in the report
  std::string format;                 //!< "obj", ..., or "arrays"
  const PolygonSoup* soup = nullptr;  //!< the caller's polygons; null: read `path`
};

Atlas run_pipeline(const InputSource& source, const UnwrapOptions& options, Progress& progress) {
  const std::string& path = source.path;
  ConfiguredStages configured = configure_stages(options.config);
  const std::unique_ptr<Segmenter> segmenter = std::move(configured.segmenter);
  const std::unique_ptr<Parameterizer> parameterizer = std::move(configured.parameterizer);
  const std::unique_ptr<Packer> packer = std::move(configured.packer);
  const QualityOptions quality = std::move(configured.quality);
  const ChartBudgetOptions& budget = configured.budget;
  const ChartSlicingOptions& slicing = configured.slicing;

  nlohmann::json report;
  nlohmann::json& stages = report["stage_seconds"];
  const Clock::time_point run_start = Clock::now();

  // Load and repair.
  Clock::time_point start = Clock::now();
  progress.report("load", 0.0);
  std::optional<PolygonSoup> file;
  if (!source.soup) file = read_polygon_soup(path);
  const PolygonSoup& soup = source.soup ? *source.soup : *file;
  stages["read"] = seconds_since(start);
  const Clock::time_point validate_start = Clock::now();
  ValidatedMesh input = validate_and_repair(soup, {.strict = options.strict});
  stages["validate"] = seconds_since(validate_start);
  check_memory_budget(path, input.mesh.num_faces());  // fail now rather than by the OOM killer
  progress.report("load", 1.0);
  stages["load"] = seconds_since(start);  // read + validate
  const ComponentLabels components = connected_components(input.mesh);
  const std::vector<ComponentInfo> component_figures = component_info(input.mesh);
  report["input"] = {{"file", path},
                     {"format", source.format},
                     {"vertices", input.report.input_vertices},
                     {"faces", input.report.input_faces},
                     {"triangles", input.mesh.num_faces()},
                     {"components", components.count},
                     {"surface_area", surface_area(input.mesh)},
                     {"bounding_box_diagonal", bounding_box(input.mesh).diagonal()}};
  nlohmann::json& component_list = report["input"]["component_topology"];
  component_list = nlohmann::json::array();
  for (size_t c = 0; c < component_figures.size() && c < 100; ++c)
    component_list.push_back({{"faces", component_figures[c].faces},
                              {"genus", component_figures[c].genus},
                              {"boundary_loops", component_figures[c].boundary_loops},
                              {"euler_characteristic", component_figures[c].euler_characteristic}});
  report["repairs"] = input.report.to_json();

  // Segment every component, one after the other.
  start = Clock::now();
  std::vector<std::vector<int>> component_faces(components.count);
  for (int f = 0; f < input.mesh.num_faces(); ++f) component_faces[components.face_component[f]].push_back(f);
  std::vector<Chart> charts;
  std::vector<int> chart_component;
  std::vector<double> component_max_stretch(components.count, 0.0);  // the segmenter's budgets
  // Component vertex (face) → vertex (face) of input.mesh, for the charts' tracking.
  std::vector<std::vector<int>> component_vertex_source(components.count), component_face_source(components.count);
  nlohmann::json segmentation_report = nlohmann::json::array();
  for (int c = 0; c < components.count; ++c) {
    const Submesh part = extract_submesh(input.mesh, component_faces[c]);
    Progress component_progress([&](std::string_view stage, double fraction) {
      progress.report(stage, (c + fraction) / components.count);
    });
    Segmentation segmentation;
    try {
      segmentation = segmenter->seeded_segment(part.mesh, component_seed(options.seed, c), component_progress);
    } catch (const TopologyError& e) {
      throw TopologyError(path + ": component " + std::to_string(c) + ": " + e.what());
    }
    if (segmentation_report.size() < 100) segmentation_report.push_back(segmentation.diagnostics);
    component_max_stretch[c] = segmentation.max_stretch;
    for (Chart& chart : segmentation.charts) {
      chart_component.push_back(c);
      charts.push_back(std::move(chart));
    }
    component_vertex_source[c] = part.vertex_source;
    component_face_source[c] = part.face_source;
  }
  progress.report("segment", 1.0);
  release_freed_memory();  // the segmenter's fields and topologies, before the charts' systems
  stages["segment"] = seconds_since(start);
  report["segmentation"] = segmentation_report;

  // Parameterize every chart; each has its own seed, and results go to fixed slots, so the
  // outcome does not depend on the number of threads.
  start = Clock::now();
  auto unfold_batch = [&](const std::vector<UnfoldRequest>& requests, std::string_view stage) {
    return unfold_charts(requests, *parameterizer, path, options.seed, stage, progress);
  };
  std::vector<UnfoldedChart> unfolded;
  {
    std::vector<UnfoldRequest> requests;
    for (size_t c = 0; c < charts.size(); ++c)
      requests.push_back({&charts[c], static_cast<int>(c), chart_component[c]});
    unfolded = unfold_batch(requests, "parameterize");
  }
  for (const UnfoldedChart& chart : unfolded)
    if (!chart.failure.empty()) throw SolverError(chart.failure);
  for (UnfoldedChart& chart : unfolded) {
    chart.stretch = chart_stretch(chart.uv, budget);
    chart.max_stretch = component_max_stretch[chart.component];
  }
  charts.clear();  // each ChartUV has its chart
  release_freed_memory();  // the Newton systems' factors
  stages["parameterize"] = seconds_since(start);
  if (chart_budget_applies(unfolded, budget)) {
    start = Clock::now();
    int next_number = static_cast<int>(unfolded.size());
    report["chart_budget"] = apply_chart_budget(
        unfolded, budget, [&](const std::vector<UnfoldRequest>& requests) { return unfold_batch(requests, "chart budget"); },
        next_number);
    stages["chart_budget"] = seconds_since(start);
  }

  const int num_unfolded = static_cast<int>(unfolded.size());
  nlohmann::json parameterize_warnings = nlohmann::json::array();
  for (const UnfoldedChart& chart : unfolded)
    for (const std::string& warning : chart.uv.warnings) parameterize_warnings.push_back(warning);
  report["parameterize_warnings"] = parameterize_warnings;
  nlohmann::json parameterize_charts = nlohmann::json::array();
  for (int c = 0; c < num_unfolded; ++c) {
    nlohmann::json chart = unfolded[c].uv.unfolding;
    chart["chart"] = c;
    chart["component"] = unfolded[c].component;
    chart["faces"] = unfolded[c].uv.chart.mesh.num_faces();
    chart["seconds"] = unfolded[c].seconds;
    chart["stretch"] = unfolded[c].stretch;  // the budget's metric and statistic (default: GL mean)
    chart["origin"] = unfolded[c].origin;
    parameterize_charts.push_back(chart);
  }
  report["parameterize_charts"] = parameterize_charts;
  std::vector<ChartUV> chart_uvs;
  std::vector<int> uv_component;  // per chart of chart_uvs
  chart_uvs.reserve(num_unfolded);
  for (UnfoldedChart& chart : unfolded) {
    chart_uvs.push_back(std::move(chart.uv));
    uv_component.push_back(chart.component);
  }

  // Pack all charts into one atlas (long ones sliced where that packs denser).
  start = Clock::now();
  report["packing"] = pack_slicing_long_charts(*packer, slicing, chart_uvs, uv_component, progress);
  stages["pack"] = seconds_since(start);
  const int num_charts = static_cast<int>(chart_uvs.size());
  // Chart vertex (face) → vertex (face) of input.mesh, or -1 for filler.
  std::vector<std::vector<int>> chart_vertex_source(num_charts), chart_face_source(num_charts);
  for (int c = 0; c < num_charts; ++c) {
    const Chart& chart = chart_uvs[c].chart;
    const int component = uv_component[c];
    chart_vertex_source[c].assign(chart.vertex_source.size(), -1);
    chart_face_source[c].assign(chart.face_source.size(), -1);
    for (size_t v = 0; v < chart.vertex_source.size(); ++v)
      if (chart.vertex_source[v] >= 0) chart_vertex_source[c][v] = component_vertex_source[component][chart.vertex_source[v]];
    for (size_t f = 0; f < chart.face_source.size(); ++f)
      if (chart.face_source[f] >= 0) chart_face_source[c][f] = component_face_source[component][chart.face_source[f]];
  }

  // Assemble: the input faces with per-corner uvs; filler faces and vertices are left out.
  Atlas atlas;
  atlas.mesh = input.mesh;
  atlas.input_face = input.face_source;
  atlas.input_vertex = input.vertex_source;
  const int nf = input.mesh.num_faces();
  atlas.uv_faces.assign(nf, Face{-1, -1, -1});
  atlas.face_chart.assign(nf, -1);
  for (int c = 0; c < num_charts; ++c) {
    const Chart& chart = chart_uvs[c].chart;
    std::vector<int> uv_index(chart.mesh.num_vertices(), -1);
    for (int f = 0; f < chart.mesh.num_faces(); ++f) {
      const int face = chart_face_source[c][f];
      if (face < 0) continue;
      if (atlas.face_chart[face] >= 0)
        throw SolverError(path + ": face " + std::to_string(face) + " is in charts " +
                          std::to_string(atlas.face_chart[face]) + " and " + std::to_string(c));
      atlas.face_chart[face] = c;
      for (int k = 0; k < 3; ++k) {
        const int chart_vertex = chart.mesh.faces[f][k];
        // Match corners by vertex: a stage may have rotated the corner order of the face.
        int corner = -1;
        for (int j = 0; j < 3; ++j)
          if (input.mesh.faces[face][j] == chart_vertex_source[c][chart_vertex]) corner = j;
        if (corner < 0)
          throw SolverError(path + ": chart " + std::to_string(c) + " changed the vertices of face " + std::to_string(face));
        if (uv_index[chart_vertex] < 0) {
          uv_index[chart_vertex] = static_cast<int>(atlas.uv.size());
          atlas.uv.push_back(chart_uvs[c].uv[chart_vertex]);
        }
        atlas.uv_faces[face][corner] = uv_index[chart_vertex];
      }
    }
  }
  for (int f = 0; f < nf; ++f)
    if (atlas.face_chart[f] < 0) throw SolverError(path + ": face " + std::to_string(f) + " is in no chart");
  // A packer that spills into UDIM tiles reports how many: tile k is [k, k+1] x [0, 1].
  const int tiles = report["packing"].value("tiles", 1);
  const std::string square = tiles > 1 ? "[0," + std::to_string(tiles) + "] x [0,1]" : "[0,1]^2";
  for (const Vec2& p : atlas.uv)
    if (!p.allFinite() || p.minCoeff() < 0.0 || p.x() > tiles || p.y() > 1.0)
      throw SolverError(path + ": the packer left a uv outside " + square);

  // A texture that is not square (packer aspect) has its charts stretched in uv by its aspect; they
  // are measured as laid out in texels, scaled so that the longer side is the unit square's.
  Atlas texel_shaped;
  if (report["packing"].contains("texture_size")) {
    const double width = report["packing"]["texture_size"][0], height = report["packing"]["texture_size"][1];
    texel_shaped = atlas;
    for (Vec2& p : texel_shaped.uv) p = Vec2(p.x() * width, p.y() * height) / std::max(width, height);
  }
  const Atlas& measured = report["packing"].contains("texture_size") ? texel_shaped : atlas;
  start = Clock::now();
  progress.report("measure", 0.0);
  report["stretch"] =
      measure_stretch(measured.mesh, measured.uv, measured.uv_faces, measured.face_chart, quality.stretch).to_json();
  report["seams"] = measure_seams(atlas.mesh, atlas.uv_faces).to_json();
  progress.report("measure", 1.0);
  stages["measure"] = seconds_since(start);
  if (quality.image.enabled) {
    start = Clock::now();
    report["image_error"] = measure_image_quality(measured, quality.image, options.seed, progress);
    stages["image_error"] = seconds_since(start);
  }
  // Measured without them, the faces validation set aside go back in: every input face in the
  // output, in input order.
  restore_dropped_faces(input, atlas);
  carry_obj_attributes(soup, atlas);
  report["input"]["restored_faces"] = input.dropped_faces.size();
  stages["total"] = seconds_since(run_start);

  report["charts"] = num_charts;
  report["seed"] = options.seed;
  // What the seed changes: the choices of these options that draw from it. The packers make none
  // (ties are broken by a total order), nor does projected Newton.
  nlohmann::json reaches = nlohmann::json::array();
  for (const std::string& choice : segmenter->seeded_choices()) reaches.push_back(choice);
  for (const std::string& choice : parameterizer->seeded_choices()) reaches.push_back(choice);
  if (quality.image.enabled) reaches.push_back("image error samples");
  report["seed_reaches"] = reaches;
  report["plugins"] = {{"segmenter", segmenter->name()}, {"parameterizer", parameterizer->name()},
                       {"packer", packer->name()}};
  report["version"] = FEATUREATLAS_VERSION;
  report["blas"] = blas_library();
  atlas.report = std::move(report);
  return atlas;
}

}  // namespace

void validate_config(const YAML::Node& config) { configure_stages(config); }

Atlas unwrap_file(const std::string& path, const UnwrapOptions& options, Progress& progress) {
  return run_pipeline({path, file_extension(path)}, options, progress);
}

Atlas unwrap_soup(const PolygonSoup& soup, const UnwrapOptions& options, Progress& progress) {
  return run_pipeline({soup.path, soup.format, &soup}, options, progress);
}

void write_atlas(const Atlas& atlas, const std::string& path, std::string_view texture_png) {
  if (is_gltf_path(path)) write_gltf(atlas, path, texture_png);
  else write_obj(atlas, path);
}

void write_obj(const Atlas& atlas, const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code error;  // a failure shows when the file cannot be opened
  if (!parent.empty()) std::filesystem::create_directories(parent, error);
  AtomicOutputFile output(path);  // whole or not at all
  std::FILE* file = output.file();
  std::fprintf(file, "# featureatlas %s: %d vertices, %d faces, %d charts\n", FEATUREATLAS_VERSION,
               atlas.mesh.num_vertices(), atlas.mesh.num_faces(),
               atlas.report.contains("charts") ? atlas.report["charts"].get<int>() : 0);
  for (const std::string& library : atlas.material_libraries) std::fprintf(file, "mtllib %s\n", library.c_str());
  // The shortest text that reads back as the same double: an OBJ's "0.151632" stays "0.151632",
  // a float32 of a binary file is written exactly.
  std::string line;
  auto put = [&](double value) {
    char text[32];
    const auto [end, ignored] = std::to_chars(text, text + sizeof(text), value);
    line.push_back(' ');
    line.append(text, end);
  };
  for (const Vec3& p : atlas.mesh.positions) {
    line = "v";
    for (int k = 0; k < 3; ++k) put(p[k]);
    line.push_back('\n');
    std::fputs(line.c_str(), file);
  }
  for (const Vec2& t : atlas.uv) {
    line = "vt";
    put(t.x());
    put(t.y());
    line.push_back('\n');
    std::fputs(line.c_str(), file);
  }
  for (const Vec3& n : atlas.normals) {
    line = "vn";
    for (int k = 0; k < 3; ++k) put(n[k]);
    line.push_back('\n');
    std::fputs(line.c_str(), file);
  }
  int material = -1;
  for (int f = 0; f < atlas.mesh.num_faces(); ++f) {
    if (!atlas.face_material.empty() && atlas.face_material[f] >= 0 && atlas.face_material[f] != material) {
      material = atlas.face_material[f];
      std::fprintf(file, "usemtl %s\n", atlas.materials[material].c_str());
    }
    const Face& v = atlas.mesh.faces[f];
    const Face& t = atlas.uv_faces[f];
    // A face gives normals on all its corners or on none (OBJ's rule).
    const bool normals = !atlas.normal_faces.empty() && *std::min_element(atlas.normal_faces[f].begin(), atlas.normal_faces[f].end()) >= 0;
    if (normals) {
      const Face& n = atlas.normal_faces[f];
      std::fprintf(file, "f %d/%d/%d %d/%d/%d %d/%d/%d\n", v[0] + 1, t[0] + 1, n[0] + 1, v[1] + 1, t[1] + 1, n[1] + 1,
                   v[2] + 1, t[2] + 1, n[2] + 1);
    } else {
      std::fprintf(file, "f %d/%d %d/%d %d/%d\n", v[0] + 1, t[0] + 1, v[1] + 1, t[1] + 1, v[2] + 1, t[2] + 1);
    }
  }
  output.commit();
}

}  // namespace fa
