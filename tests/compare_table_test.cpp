#include "apps/pipeline/compare_table.hpp"

#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "tests/harness_fixtures.hpp"

namespace fa {
namespace {

using nlohmann::json;

// Three meshes, a baseline `gl` and a variant `s`, three seeds each; one baseline run of b failed.
std::vector<json> known_records() {
  struct Run {
    const char* mesh;
    const char* variant;
    int seed;
    double charts, gl, image;  // gl < 0: not in the report
    bool ok = true;
  };
  const Run runs[] = {
      {"a", "gl", 1, 10, 0.3, 0.050},  {"a", "gl", 2, 10, 0.3, 0.054},  {"a", "gl", 3, 10, 0.3, 0.052},
      {"a", "s", 1, 12, 0.4, 0.055},   {"a", "s", 2, 12, 0.4, 0.057},   {"a", "s", 3, 12, 0.4, 0.056},
      {"b", "gl", 1, 8, -1, 0.040},    {"b", "gl", 2, 8, -1, 0.044},    {"b", "gl", 3, 8, -1, 0, false},
      {"b", "s", 1, 8, -1, 0.041},     {"b", "s", 2, 8, -1, 0.045},     {"b", "s", 3, 8, -1, 0.043},
      {"c", "gl", 1, 5, -1, 0.030},    {"c", "gl", 2, 5, -1, 0.030},    {"c", "gl", 3, 5, -1, 0.030},
      {"c", "s", 1, 4, -1, 0.029},     {"c", "s", 2, 4, -1, 0.027},     {"c", "s", 3, 4, -1, 0.028},
  };
  std::vector<json> records;
  for (const Run& run : runs) {
    json record = {{"run", std::string(run.mesh) + ".obj|" + run.variant + "|seed=" + std::to_string(run.seed) + "|rep=0"},
                   {"index", records.size()},
                   {"mesh", std::string("/m/") + run.mesh + ".obj"},
                   {"model", run.mesh},
                   {"variant", run.variant},
                   {"seed", run.seed}};
    if (!run.ok) {
      record["status"] = "failed";
      record["error"] = "exit code 3\nsecond line";
    } else {
      record["status"] = "ok";
      record["report"]["charts"] = run.charts;
      if (run.gl >= 0) record["report"]["stretch"]["gl_mean_E"] = run.gl;
      record["report"]["image_error"]["sizes"]["128"]["rendered_rms"] = run.image;
    }
    records.push_back(record);
  }
  return records;
}

// Worked by hand: image error 128, seed by seed, a: +10.00, +5.56, +7.69 % (median 7.69); b: +2.50,
// +2.27 (seed 3 of the baseline failed; median 2.39); c: -3.33, -10.00, -6.67 (median -6.67). The
// ranks 3, 1, 2 of those medians give W+ = 4, W- = 2, and 6 of the 8 sign patterns of ranks
// {1, 2, 3} are as far from the centre 3 (all but the two with W+ = 3): p = 0.75. Charts: +20, 0,
// -20: the zero is dropped, the tie shares rank 1.5, p = 1.
TEST(CompareTable, ReproducesAKnownTable) {
  const std::string expected =
      "Per mesh and variant: median over seeds and repetitions (min–max over the runs).\n\n"
      "| model | variant | runs ok | charts | GL mean E | Sander L2 | packing | image error 128 | image error 256 |\n"
      "|---|---|---:|---:|---:|---|---|---:|---|\n"
      "| a | gl | 3/3 | 10.0 (10.0–10.0) | 0.300 (0.300–0.300) | – | – | 0.0520 (0.0500–0.0540) | – |\n"
      "| a | s | 3/3 | 12.0 (12.0–12.0) | 0.400 (0.400–0.400) | – | – | 0.0560 (0.0550–0.0570) | – |\n"
      "| b | gl | 2/3 | 8.0 (8.0–8.0) | – | – | – | 0.0420 (0.0400–0.0440) | – |\n"
      "| b | s | 3/3 | 8.0 (8.0–8.0) | – | – | – | 0.0430 (0.0410–0.0450) | – |\n"
      "| c | gl | 3/3 | 5.0 (5.0–5.0) | – | – | – | 0.0300 (0.0300–0.0300) | – |\n"
      "| c | s | 3/3 | 4.0 (4.0–4.0) | – | – | – | 0.0280 (0.0270–0.0290) | – |\n"
      "\n"
      "- failed: b.obj|gl|seed=3|rep=0: exit code 3\n"
      "\n"
      "Per mesh: median over the seeds and repetitions both ran of the paired difference to the baseline 'gl' in "
      "percent, 100 (variant - baseline) / baseline, run by run (one seed is one segmentation for every variant)."
      "\n\n"
      "| model | variant | charts difference (%) | GL mean E difference (%) | Sander L2 difference (%) | "
      "packing difference (%) | image error 128 difference (%) | image error 256 difference (%) |\n"
      "|---|---|---:|---:|---|---|---:|---|\n"
      "| a | s | 20.00 | 33.33 | – | – | 7.69 | – |\n"
      "| b | s | 0.00 | – | – | – | 2.39 | – |\n"
      "| c | s | -20.00 | – | – | – | -6.67 | – |\n"
      "\n"
      "Across meshes, against 'gl': median of the per-mesh differences, the meshes where the variant is lower, and "
      "the two-sided Wilcoxon signed-rank test of the differences (zeros dropped; exact up to 25 meshes, else the "
      "normal approximation with tie and continuity corrections).\n\n"
      "| variant | figure | meshes | median difference (%) | lower on | W+ | W- | p | test |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---|\n"
      "| s | charts | 3 | 0.00 | 1 of 3 | 1.5 | 1.5 | 1 | exact |\n"
      "| s | GL mean E | 1 | 33.33 | 0 of 1 | 1.0 | 0.0 | 1 | exact |\n"
      "| s | image error 128 | 3 | 2.39 | 1 of 3 | 4.0 | 2.0 | 0.75 | exact |\n"
      "\n"
      "- image error 128: 's' lower than 'gl' on 1 of 3 meshes, median difference 2.39 %, p = 0.75\n";
  EXPECT_EQ(render_tables(make_compare_tables(known_records(), {"gl"}), TableFormat::Markdown), expected);
}

TEST(CompareTable, CsvAndLatexHoldTheSameCells) {
  const std::vector<Table> tables = make_compare_tables(known_records(), {"gl"});
  const std::string csv = render_tables(tables, TableFormat::Csv);
  EXPECT_NE(csv.find("model,variant,charts difference (%),"), std::string::npos);
  EXPECT_NE(csv.find("\nc,s,-20.00,,,,-6.67,\n"), std::string::npos);
  EXPECT_NE(csv.find("\ns,image error 128,3,2.39,1 of 3,4.0,2.0,0.75,exact\n"), std::string::npos);
  const std::string latex = render_tables(tables, TableFormat::Latex);
  EXPECT_NE(latex.find("a & gl & 3/3 & 10.0 (10.0--10.0) & 0.300 (0.300--0.300) & -- & -- & "
                       "0.0520 (0.0500--0.0540) & -- \\\\"),
            std::string::npos);
}

TEST(CompareTable, BootstrapSpreadStaysWithinTheRuns) {
  const std::vector<Table> tables = make_compare_tables(known_records(), {"gl", Spread::Bootstrap});
  EXPECT_NE(tables[0].caption.find("bootstrap"), std::string::npos);
  // Three runs: every resampled median is one of them.
  EXPECT_EQ(tables[0].rows[0][7].substr(0, 6), "0.0520");
  EXPECT_EQ(tables[1].rows, make_compare_tables(known_records(), {"gl"})[1].rows);
}

TEST(CompareTable, BadBaselineOrSpreadIsAnError) {
  try {
    make_compare_tables(known_records(), {"sander"});
    FAIL() << "an unknown baseline was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'sander' has no runs; the variants are gl, s"), std::string::npos);
  }
  EXPECT_THROW(parse_spread("ci"), ConfigError);
  EXPECT_EQ(parse_spread("bootstrap"), Spread::Bootstrap);
}

TEST(CompareTable, CommandLineChecksTheBaseline) {
  testing::ScratchDir dir;
  std::string lines;
  for (const json& record : known_records()) lines += record.dump() + "\n";
  testing::write_text(dir / "r.jsonl", lines);
  const testing::CliResult ok = testing::run_cli("table r.jsonl --layout compare --baseline gl --format csv", dir.path());
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("\na,s,20.00,33.33,,,7.69,\n"), std::string::npos) << ok.output;
  const testing::CliResult unknown = testing::run_cli("table r.jsonl --layout compare --baseline sander", dir.path());
  EXPECT_NE(unknown.exit_code, 0);
  EXPECT_NE(unknown.output.find("baseline variant 'sander' has no runs"), std::string::npos) << unknown.output;
  const testing::CliResult missing = testing::run_cli("table r.jsonl --layout compare", dir.path());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("--baseline VARIANT"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace fa
