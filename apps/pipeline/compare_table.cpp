#include "apps/pipeline/compare_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <optional>

#include "apps/pipeline/statistics.hpp"
#include "core/errors.hpp"

namespace fa {
namespace {

using nlohmann::json;

struct Figure {
  const char* name;
  const char* pointer;
  int decimals;
};

const Figure kFigures[] = {
    {"charts", ReportFields::patches, 1},
    {"GL mean E", ReportFields::stretch_green_lagrange, 3},
    {"Sander L2", ReportFields::stretch_sander, 3},
    {"packing", ReportFields::packing_ratio, 3},
    {"image error 128", ReportFields::image_error_128, 4},
    {"image error 256", ReportFields::image_error_256, 4},
};

std::optional<double> figure_of(const json& record, const char* pointer) {
  const json::json_pointer where(pointer);
  if (!record.contains(where) || !record.at(where).is_number()) return std::nullopt;
  return record.at(where).get<double>();
}

//! The figure of every successful run of the group that has it.
std::vector<double> values(const RunGroup& group, const char* pointer) {
  std::vector<double> list;
  for (const json* record : group.ok)
    if (const std::optional<double> value = figure_of(*record, pointer)) list.push_back(*value);
  return list;
}

//! The group's successful runs by (seed, repetition).
std::map<std::pair<std::uint64_t, long>, const json*> runs_by_seed(const RunGroup& group) {
  std::map<std::pair<std::uint64_t, long>, const json*> runs;
  for (const json* record : group.ok)
    runs.emplace(std::pair{record->value("seed", std::uint64_t{0}), record->value("repetition", 0L)}, record);
  return runs;
}

//! 100 (variant - baseline) / baseline for every (seed, repetition) both have the figure of.
std::vector<double> paired_differences(const RunGroup& baseline, const RunGroup& variant, const char* pointer) {
  const auto variant_runs = runs_by_seed(variant);
  std::vector<double> differences;
  for (const auto& [key, record] : runs_by_seed(baseline)) {
    const auto other = variant_runs.find(key);
    if (other == variant_runs.end()) continue;
    const std::optional<double> b = figure_of(*record, pointer), v = figure_of(*other->second, pointer);
    if (b && v && *b > 0.0) differences.push_back(100.0 * (*v - *b) / *b);
  }
  return differences;
}

std::string number(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string p_value_text(double p) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", p);
  return text;
}

}  // namespace

Spread parse_spread(const std::string& name) {
  if (name == "min-max") return Spread::MinMax;
  if (name == "bootstrap") return Spread::Bootstrap;
  throw ConfigError("spread '" + name + "': expected min-max or bootstrap");
}

std::vector<Table> make_compare_tables(const std::vector<json>& records, const CompareOptions& options) {
  const std::vector<RunGroup> groups = group_runs(records);
  std::vector<std::string> variants, meshes;
  for (const RunGroup& group : groups) {
    if (std::find(variants.begin(), variants.end(), group.variant) == variants.end())
      variants.push_back(group.variant);
    if (meshes.empty() || meshes.back() != group.mesh) meshes.push_back(group.mesh);
  }
  if (std::find(variants.begin(), variants.end(), options.baseline) == variants.end()) {
    std::string valid;
    for (const std::string& v : variants) valid += (valid.empty() ? "" : ", ") + v;
    throw ConfigError("compare: baseline variant '" + options.baseline + "' has no runs; the variants are " + valid);
  }

  const std::string spread_name =
      options.spread == Spread::MinMax ? "min–max over the runs" : "bootstrap 95 % interval of the median";
  Table per_mesh;
  per_mesh.caption = "Per mesh and variant: median over seeds and repetitions (" + spread_name + ").";
  per_mesh.header = {"model", "variant", "runs ok"};
  for (const Figure& figure : kFigures) per_mesh.header.push_back(figure.name);

  std::map<std::pair<std::string, std::string>, const RunGroup*> group_of;  // (mesh, variant)
  std::map<std::string, std::string> model_of;
  for (const RunGroup& group : groups) {
    group_of[{group.mesh, group.variant}] = &group;
    model_of[group.mesh] = group.model;
    std::vector<std::string> row{group.model, group.variant,
                                 std::to_string(group.ok.size()) + "/" + std::to_string(group.total())};
    for (const Figure& figure : kFigures) {
      const std::vector<double> list = values(group, figure.pointer);
      if (list.empty()) {
        row.push_back("–");
        continue;
      }
      Interval spread{*std::min_element(list.begin(), list.end()), *std::max_element(list.begin(), list.end())};
      if (options.spread == Spread::Bootstrap) spread = bootstrap_median_interval(list);
      row.push_back(number(median(list), figure.decimals) + " (" + number(spread.low, figure.decimals) + "–" +
                    number(spread.high, figure.decimals) + ")");
    }
    per_mesh.rows.push_back(row);
    add_failure_notes(group, per_mesh.notes);
  }

  Table paired;
  paired.caption = "Per mesh: median over the seeds and repetitions both ran of the paired difference to the "
                   "baseline '" + options.baseline + "' in percent, 100 (variant - baseline) / baseline, run by "
                   "run (one seed is one segmentation for every variant).";
  paired.header = {"model", "variant"};
  for (const Figure& figure : kFigures) paired.header.push_back(std::string(figure.name) + " difference (%)");
  // Per (variant, figure), the per-mesh differences over the meshes that have any pair.
  std::map<std::pair<std::string, size_t>, std::vector<double>> differences;
  for (const std::string& mesh : meshes) {
    const auto base = group_of.find({mesh, options.baseline});
    for (const std::string& variant : variants) {
      if (variant == options.baseline) continue;
      const auto other = group_of.find({mesh, variant});
      if (other == group_of.end() || base == group_of.end()) {
        paired.notes.push_back(model_of[mesh] + ": no runs of variant '" +
                               (base == group_of.end() ? options.baseline : variant) + "'; not paired");
        continue;
      }
      std::vector<std::string> row{model_of[mesh], variant};
      for (size_t f = 0; f < std::size(kFigures); ++f) {
        const std::vector<double> runs = paired_differences(*base->second, *other->second, kFigures[f].pointer);
        if (runs.empty()) {
          row.push_back("–");
          continue;
        }
        differences[{variant, f}].push_back(median(runs));
        row.push_back(number(median(runs), 2));
      }
      paired.rows.push_back(row);
    }
  }

  Table across;
  across.caption = "Across meshes, against '" + options.baseline +
                   "': median of the per-mesh differences, the meshes where the variant is lower, "
                   "and the two-sided Wilcoxon signed-rank test of the differences (zeros dropped; "
                   "exact up to " + std::to_string(kWilcoxonExactLimit) +
                   " meshes, else the normal approximation with tie and continuity corrections).";
  across.header = {"variant", "figure", "meshes", "median difference (%)", "lower on", "W+", "W-", "p", "test"};
  for (const std::string& variant : variants) {
    if (variant == options.baseline) continue;
    for (size_t f = 0; f < std::size(kFigures); ++f) {
      const auto found = differences.find({variant, f});
      if (found == differences.end()) continue;
      const std::vector<double>& d = found->second;
      const WilcoxonResult test = wilcoxon_signed_rank(d);
      const long lower = std::count_if(d.begin(), d.end(), [](double x) { return x < 0.0; });
      const std::string lower_on = std::to_string(lower) + " of " + std::to_string(d.size());
      across.rows.push_back({variant, kFigures[f].name, std::to_string(d.size()), number(median(d), 2), lower_on,
                             number(test.w_plus, 1), number(test.w_minus, 1), p_value_text(test.p_value),
                             test.exact ? "exact" : "normal"});
      if (std::string(kFigures[f].name).rfind("image error", 0) == 0)
        across.notes.push_back(kFigures[f].name + std::string(": '") + variant + "' lower than '" + options.baseline +
                               "' on " + lower_on + " meshes, median difference " + number(median(d), 2) +
                               " %, p = " + p_value_text(test.p_value) +
                               (test.zeros ? " (" + std::to_string(test.zeros) + " equal)" : ""));
    }
  }
  return {per_mesh, paired, across};
}

std::string render_tables(const std::vector<Table>& tables, TableFormat format) {
  std::string text;
  for (size_t t = 0; t < tables.size(); ++t) {
    if (t > 0) text += "\n";
    text += render_table(tables[t], format);
  }
  return text;
}

}  // namespace fa
