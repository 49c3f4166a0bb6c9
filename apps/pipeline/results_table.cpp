#include "apps/pipeline/results_table.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "apps/pipeline/paper_tables.hpp"
#include "core/errors.hpp"

namespace fa {
namespace {

using nlohmann::json;

constexpr const char* kMissing = "–";

}  // namespace

std::vector<RunGroup> group_runs(const std::vector<json>& records) {
  std::map<std::pair<std::string, std::string>, RunGroup> groups;
  std::set<std::string> seen;
  for (const json& record : records) {
    // Shards merged twice, or a resumed file, may repeat a run: the first record counts.
    if (!seen.insert(record.at("run").get<std::string>()).second) continue;
    const std::string mesh = record.value("mesh", "");
    const std::string variant = record.value("variant", "");
    RunGroup& group = groups[{mesh, variant}];
    const long index = record.value("index", 0L);
    if (group.total() == 0) {
      group.mesh = mesh;
      group.model = record.value("model", std::filesystem::path(mesh).stem().string());
      group.variant = variant;
      group.first_index = index;
    }
    group.first_index = std::min(group.first_index, index);
    (record.value("status", "") == "ok" ? group.ok : group.failed).push_back(&record);
  }
  std::vector<RunGroup> list;
  for (auto& [key, group] : groups) list.push_back(std::move(group));
  std::sort(list.begin(), list.end(), [](const RunGroup& a, const RunGroup& b) {
    return std::tie(a.mesh, a.first_index) < std::tie(b.mesh, b.first_index);
  });
  return list;
}

namespace {

//! Mean of a numeric field over the group's successful runs; nullopt when none has it.
std::optional<double> mean(const RunGroup& group, const char* pointer) {
  const json::json_pointer where(pointer);
  double sum = 0;
  int count = 0;
  for (const json* record : group.ok) {
    if (!record->contains(where)) continue;
    const json& value = record->at(where);
    if (value.is_array()) {  // a count given as the list of items
      sum += static_cast<double>(value.size());
    } else if (value.is_number()) {
      sum += value.get<double>();
    } else {
      continue;
    }
    ++count;
  }
  if (count == 0) return std::nullopt;
  return sum / count;
}

std::string fixed(std::optional<double> value, int decimals) {
  if (!value || !std::isfinite(*value)) return kMissing;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, *value);
  return text;
}

//! A count: an integer, or one decimal when runs disagree.
std::string count(std::optional<double> value) {
  if (!value) return kMissing;
  return fixed(value, std::abs(*value - std::round(*value)) < 1e-9 ? 0 : 1);
}

std::string percent(double value) {
  return fixed(value, 2) + "%";
}

std::string runs_cell(const RunGroup& group) {
  return std::to_string(group.ok.size()) + "/" + std::to_string(group.total());
}

}  // namespace

void add_failure_notes(const RunGroup& group, std::vector<std::string>& notes) {
  for (const json* record : group.failed) {
    std::string error = record->value("error", "");
    error = error.substr(0, error.find('\n'));
    notes.push_back(record->value("status", "failed") + ": " + record->at("run").get<std::string>() +
                    (error.empty() ? "" : ": " + error));
  }
}

namespace {

bool numeric_cell(const std::string& cell) {
  return !cell.empty() &&
         (std::isdigit(static_cast<unsigned char>(cell[0])) ||
          (cell.size() > 1 && cell[0] == '-' && std::isdigit(static_cast<unsigned char>(cell[1]))));
}

//! A column is right-aligned when every cell with content is a number.
std::vector<bool> numeric_columns(const Table& table) {
  std::vector<bool> numeric(table.header.size(), true);
  for (size_t c = 0; c < table.header.size(); ++c) {
    bool any = false;
    for (const auto& row : table.rows) {
      if (row[c].empty() || row[c] == kMissing) continue;
      any = true;
      if (!numeric_cell(row[c])) numeric[c] = false;
    }
    numeric[c] = numeric[c] && any;
  }
  return numeric;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string latex_text(const std::string& text) {
  std::string escaped;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (text.compare(i, std::string(kMissing).size(), kMissing) == 0) {
      escaped += "--";
      i += std::string(kMissing).size() - 1;
    } else if (c == '%' || c == '&' || c == '#' || c == '_' || c == '$' || c == '{' || c == '}') {
      escaped += std::string("\\") + c;
    } else {
      escaped += c;
    }
  }
  return escaped;
}

std::string markdown_cell(const std::string& text) {
  std::string escaped;
  for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  return escaped;
}

}  // namespace

TableFormat parse_table_format(const std::string& name) {
  if (name == "markdown") return TableFormat::Markdown;
  if (name == "csv") return TableFormat::Csv;
  if (name == "latex") return TableFormat::Latex;
  throw ConfigError("table format '" + name + "': expected markdown, csv or latex");
}

std::string render_table(const Table& table, TableFormat format) {
  std::ostringstream out;
  const std::vector<bool> numeric = numeric_columns(table);
  switch (format) {
    case TableFormat::Markdown: {
      if (!table.caption.empty()) out << table.caption << "\n\n";
      out << "|";
      for (const std::string& h : table.header) out << " " << markdown_cell(h) << " |";
      out << "\n|";
      for (size_t c = 0; c < table.header.size(); ++c) out << (numeric[c] ? "---:|" : "---|");
      out << "\n";
      for (const auto& row : table.rows) {
        out << "|";
        for (const std::string& cell : row) out << " " << markdown_cell(cell) << " |";
        out << "\n";
      }
      if (!table.notes.empty()) {
        out << "\n";
        for (const std::string& note : table.notes) out << "- " << note << "\n";
      }
      break;
    }
    case TableFormat::Csv: {
      for (size_t c = 0; c < table.header.size(); ++c) out << (c ? "," : "") << csv_field(table.header[c]);
      out << "\n";
      for (const auto& row : table.rows) {
        for (size_t c = 0; c < row.size(); ++c)
          out << (c ? "," : "") << csv_field(row[c] == kMissing ? "" : row[c]);
        out << "\n";
      }
      break;
    }
    case TableFormat::Latex: {
      out << "\\begin{table}\n\\centering\n";
      if (!table.caption.empty()) out << "\\caption{" << latex_text(table.caption) << "}\n";
      out << "\\begin{tabular}{";
      for (size_t c = 0; c < table.header.size(); ++c) out << (numeric[c] ? "r" : "l");
      out << "}\n\\hline\n";
      for (size_t c = 0; c < table.header.size(); ++c) out << (c ? " & " : "") << latex_text(table.header[c]);
      out << " \\\\\n\\hline\n";
      for (const auto& row : table.rows) {
        for (size_t c = 0; c < row.size(); ++c) out << (c ? " & " : "") << latex_text(row[c]);
        out << " \\\\\n";
      }
      out << "\\hline\n\\end{tabular}\n\\end{table}\n";
      for (const std::string& note : table.notes) out << "% " << note << "\n";
      break;
    }
  }
  return out.str();
}

Table make_table1(const std::vector<json>& records) {
  const std::vector<RunGroup> groups = group_runs(records);
  std::set<std::string> variants;
  for (const RunGroup& group : groups) variants.insert(group.variant);
  const bool show_variant = variants.size() > 1;

  Table table;
  table.caption =
      "Table I: average stretch (Green-Lagrange) and times in seconds for patch creation and unfolding "
      "(featureatlas: this machine, mean over runs; paper: its own model, 2.4 GHz PC).";
  table.header = {"model"};
  if (show_variant) table.header.push_back("variant");
  for (const char* h : {"source", "#polygons", "#patches", "stretch (GL)", "patch creation (s)",
                        "patch unfolding (s)", "runs ok"})
    table.header.push_back(h);

  for (size_t g = 0; g < groups.size(); ++g) {
    const RunGroup& group = groups[g];
    std::vector<std::string> row{group.model};
    if (show_variant) row.push_back(group.variant);
    const std::optional<double> polygons = mean(group, ReportFields::polygons);
    for (const std::string& cell :
         {std::string("featureatlas"), count(polygons), count(mean(group, ReportFields::patches)),
          fixed(mean(group, ReportFields::stretch_green_lagrange), 3),
          fixed(mean(group, ReportFields::patch_creation_seconds), 2),
          fixed(mean(group, ReportFields::patch_unfolding_seconds), 2), runs_cell(group)})
      row.push_back(cell);
    table.rows.push_back(row);
    add_failure_notes(group, table.notes);

    // The paper's row once per model, after the model's last variant.
    if (g + 1 < groups.size() && groups[g + 1].model == group.model) continue;
    const std::optional<std::string> model = paper_model_of(group.model);
    const PaperTable1Row* paper =
        model ? paper_table1_row(*model, polygons ? static_cast<int>(*polygons) : 0) : nullptr;
    if (!paper) continue;
    std::vector<std::string> paper_row{group.model};
    if (show_variant) paper_row.push_back("");
    for (const std::string& cell :
         {"paper: " + paper->model, std::to_string(paper->polygons), std::to_string(paper->patches),
          fixed(paper->stretch_green_lagrange, 2), std::to_string(paper->patch_creation_seconds),
          std::to_string(paper->patch_unfolding_seconds), std::string()})
      paper_row.push_back(cell);
    table.rows.push_back(paper_row);
  }
  return table;
}

Table make_table2(const std::vector<json>& records, const std::string& sander,
                  const std::string& green_lagrange) {
  const std::vector<RunGroup> groups = group_runs(records);
  Table table;
  table.caption =
      "Table II: optimization guided by Sander's metric (S) against Green-Lagrange (GL); image error "
      "as the percent difference 100 (E_S - E_GL) / E_GL (featureatlas: this machine, mean over runs; "
      "paper: its own model).";
  table.header = {
      "model",           "source",      "Sander stretch (S)", "Sander stretch (GL)", "GL stretch (S)",
      "GL stretch (GL)", "packing (S)", "packing (GL)",       "image error 128",     "image error 256",
      "runs ok"};

  std::vector<std::string> meshes;
  for (const RunGroup& group : groups)
    if (meshes.empty() || meshes.back() != group.mesh) meshes.push_back(group.mesh);
  for (const std::string& mesh : meshes) {
    const RunGroup* s = nullptr;
    const RunGroup* gl = nullptr;
    for (const RunGroup& group : groups) {
      if (group.mesh != mesh) continue;
      if (group.variant == sander) s = &group;
      if (group.variant == green_lagrange) gl = &group;
    }
    if (!s || !gl) {
      table.notes.push_back(std::filesystem::path(mesh).filename().string() + ": no runs of variant '" +
                            (s ? green_lagrange : sander) + "'; left out");
      continue;
    }
    add_failure_notes(*s, table.notes);
    add_failure_notes(*gl, table.notes);
    const auto percent_difference = [&](const char* pointer) {
      const std::optional<double> es = mean(*s, pointer);
      const std::optional<double> egl = mean(*gl, pointer);
      if (!es || !egl || *egl <= 0) return std::string(kMissing);
      return percent(100.0 * (*es - *egl) / *egl);
    };
    table.rows.push_back(
        {s->model, "featureatlas", fixed(mean(*s, ReportFields::stretch_sander), 3),
         fixed(mean(*gl, ReportFields::stretch_sander), 3),
         fixed(mean(*s, ReportFields::stretch_green_lagrange), 3),
         fixed(mean(*gl, ReportFields::stretch_green_lagrange), 3),
         fixed(mean(*s, ReportFields::packing_ratio), 3), fixed(mean(*gl, ReportFields::packing_ratio), 3),
         percent_difference(ReportFields::image_error_128), percent_difference(ReportFields::image_error_256),
         runs_cell(*s) + " " + runs_cell(*gl)});

    const std::optional<std::string> model = paper_model_of(s->model);
    const PaperTable2Row* paper = model ? paper_table2_row(*model) : nullptr;
    if (!paper) continue;
    table.rows.push_back({s->model, "paper: " + paper->model, fixed(paper->sander_stretch_sander, 2),
                          fixed(paper->sander_stretch_green_lagrange, 2), fixed(paper->gl_stretch_sander, 2),
                          fixed(paper->gl_stretch_green_lagrange, 2), fixed(paper->packing_sander, 2),
                          fixed(paper->packing_green_lagrange, 2), percent(paper->image_error_percent_128),
                          percent(paper->image_error_percent_256), ""});
  }
  return table;
}

Table make_summary_table(const std::vector<json>& records) {
  Table table;
  table.caption = "Atlas figures as in PEERS.md (mean over runs; image RMS in PEERS.md's surface form).";
  table.header = {"model",   "variant",       "charts",        "GL mean E",   "Sander L2", "flipped", "packing",
                  "image RMS 128", "image RMS 256", "seam length", "seconds", "peak MB", "runs ok"};
  for (const RunGroup& group : group_runs(records)) {
    table.rows.push_back({group.model, group.variant, count(mean(group, ReportFields::patches)),
                          fixed(mean(group, ReportFields::stretch_green_lagrange), 3),
                          fixed(mean(group, ReportFields::stretch_sander), 3),
                          count(mean(group, ReportFields::flipped)),
                          fixed(mean(group, ReportFields::packing_ratio), 3),
                          fixed(mean(group, ReportFields::surface_rms_128), 4),
                          fixed(mean(group, ReportFields::surface_rms_256), 4),
                          fixed(mean(group, ReportFields::seam_length), 2),
                          fixed(mean(group, ReportFields::total_seconds), 2),
                          fixed(mean(group, ReportFields::peak_memory_mb), 0), runs_cell(group)});
    add_failure_notes(group, table.notes);
  }
  return table;
}

}  // namespace fa
