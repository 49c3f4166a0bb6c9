#pragma once
// Tables from suite results (results_file.hpp), shaped like the paper's Tables I and II, with the
// paper's published figures in a row under ours where the model is the same.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fa {

//! A rendered-format-independent table: cells are already formatted text.
struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  //!< each as long as `header`
  std::vector<std::string> notes;              //!< shown under the table (not in CSV)
};

enum class TableFormat { Markdown, Csv, Latex };

//! The runs of one (mesh, variant) in suite results.
struct RunGroup {
  std::string mesh;
  std::string model;  //!< the mesh file's stem
  std::string variant;
  long first_index = 0;
  std::vector<const nlohmann::json*> ok;  //!< into the records given to group_runs
  std::vector<const nlohmann::json*> failed;
  int total() const { return static_cast<int>(ok.size() + failed.size()); }
};

//! The records grouped by (mesh, variant), in mesh order, then the order of the variants' first
//! runs; a run id seen twice (shards merged twice, a resumed file) counts once.
std::vector<RunGroup> group_runs(const std::vector<nlohmann::json>& records);

//! One line per failed or timed-out run of the group: its id, status and the first line of its error.
void add_failure_notes(const RunGroup& group, std::vector<std::string>& notes);

//! "markdown", "csv" or "latex". \throw ConfigError otherwise.
TableFormat parse_table_format(const std::string& name);

std::string render_table(const Table& table, TableFormat format);

//! Table I: per mesh (and variant, when there are several) #polygons, #patches, stretch (GL),
//! patch creation and unfolding time, means over the successful runs; the paper's row under it.
Table make_table1(const std::vector<nlohmann::json>& records);

//! Table II: per mesh, the run of variant `sander` against the run of variant `green_lagrange`:
//! Sander's and GL stretch after each, packing ratio after each, and the image error at 128 and
//! 256 texels as the percent difference 100 (E_sander - E_gl) / E_gl; the paper's row under it.
Table make_table2(const std::vector<nlohmann::json>& records, const std::string& sander,
                  const std::string& green_lagrange);

//! The figures PEERS.md compares tools by, per mesh and variant (means over the successful runs):
//! charts, GL mean E, Sander L2, flipped triangles, packing, image RMS at 128 and 256 (PEERS.md's
//! surface form), seam length over sqrt(surface area), the whole run's seconds and peak memory.
Table make_summary_table(const std::vector<nlohmann::json>& records);

//! The figures a table reads from a run's record, by JSON pointer into the record, in one place
//! so that the tables follow the pipeline's report.
struct ReportFields {
  static constexpr const char* polygons = "/report/input/faces";
  static constexpr const char* patches = "/report/charts";
  static constexpr const char* stretch_green_lagrange = "/report/stretch/gl_mean_E";
  static constexpr const char* stretch_sander = "/report/stretch/sander_L2";
  static constexpr const char* patch_creation_seconds = "/report/stage_seconds/segment";
  static constexpr const char* patch_unfolding_seconds = "/report/stage_seconds/parameterize";
  static constexpr const char* packing_ratio = "/report/packing/efficiency";
  static constexpr const char* image_error_128 = "/report/image_error/sizes/128/rendered_rms";
  static constexpr const char* image_error_256 = "/report/image_error/sizes/256/rendered_rms";
  static constexpr const char* flipped = "/report/stretch/flipped";
  static constexpr const char* surface_rms_128 = "/report/image_error/sizes/128/surface_rms";
  static constexpr const char* surface_rms_256 = "/report/image_error/sizes/256/surface_rms";
  static constexpr const char* seam_length = "/report/seams/length_over_sqrt_area";
  static constexpr const char* total_seconds = "/report/stage_seconds/total";
  static constexpr const char* peak_memory_mb = "/peak_memory_mb";
};

}  // namespace fa
