#include "apps/pipeline/results_table.hpp"

#include <gtest/gtest.h>

#include "apps/pipeline/paper_tables.hpp"
#include "apps/pipeline/results_file.hpp"
#include "core/errors.hpp"
#include "tests/harness_fixtures.hpp"

namespace fa {
namespace {

using nlohmann::json;

struct Figures {
  double faces, charts, gl, sander, creation, unfolding, packing, error128, error256;
};

json record(const std::string& mesh, const std::string& variant, int index, const Figures& f) {
  json r = {{"run", mesh + "|" + variant + "|seed=1|rep=" + std::to_string(index)},
            {"mesh", "/data/" + mesh},
            {"model", mesh.substr(0, mesh.find('.'))},
            {"variant", variant},
            {"index", index},
            {"status", "ok"}};
  r[json::json_pointer(ReportFields::polygons)] = f.faces;
  r[json::json_pointer(ReportFields::patches)] = f.charts;
  r[json::json_pointer(ReportFields::stretch_green_lagrange)] = f.gl;
  r[json::json_pointer(ReportFields::stretch_sander)] = f.sander;
  r[json::json_pointer(ReportFields::patch_creation_seconds)] = f.creation;
  r[json::json_pointer(ReportFields::patch_unfolding_seconds)] = f.unfolding;
  r[json::json_pointer(ReportFields::packing_ratio)] = f.packing;
  r[json::json_pointer(ReportFields::image_error_128)] = f.error128;
  r[json::json_pointer(ReportFields::image_error_256)] = f.error256;
  return r;
}

json failed(const std::string& mesh, const std::string& variant, int index, const std::string& status,
            const std::string& error) {
  return {{"run", mesh + "|" + variant + "|seed=1|rep=" + std::to_string(index)},
          {"mesh", "/data/" + mesh},
          {"model", mesh.substr(0, mesh.find('.'))},
          {"variant", variant},
          {"index", index},
          {"status", status},
          {"error", error}};
}

std::vector<json> table1_records() {
  return {record("bunny.obj", "base", 0, {10000, 7, 0.2, 1.01, 1.5, 2.25, 0.6, 0.05, 0.02}),
          record("bunny.obj", "base", 1, {10000, 8, 0.3, 1.03, 2.5, 2.75, 0.7, 0.07, 0.03}),
          failed("rabbit.off", "base", 2, "timeout", "killed after 60 s"),
          record("torus.obj", "base", 3, {4608, 2, 0.1234, 1.0, 0.25, 0.5, 0.5, 0.1, 0.05})};
}

TEST(ResultsTable, Table1MarkdownReproducesAKnownTableExactly) {
  const std::string expected =
      "Table I: average stretch (Green-Lagrange) and times in seconds for patch creation and unfolding "
      "(featureatlas: this machine, mean over runs; paper: its own model, 2.4 GHz PC).\n"
      "\n"
      "| model | source | #polygons | #patches | stretch (GL) | patch creation (s) | patch unfolding (s) | "
      "runs ok |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|\n"
      "| bunny | featureatlas | 10000 | 7.5 | 0.250 | 2.00 | 2.50 | 2/2 |\n"
      "| bunny | paper: bunny | 10000 | 6 | 0.23 | 67 | 508 |  |\n"
      "| rabbit | featureatlas | – | – | – | – | – | 0/1 |\n"
      "| torus | featureatlas | 4608 | 2 | 0.123 | 0.25 | 0.50 | 1/1 |\n"
      "\n"
      "- timeout: rabbit.off|base|seed=1|rep=2: killed after 60 s\n";
  EXPECT_EQ(render_table(make_table1(table1_records()), TableFormat::Markdown), expected);
}

TEST(ResultsTable, Table1CsvAndLatex) {
  const Table table = make_table1(table1_records());
  EXPECT_EQ(render_table(table, TableFormat::Csv),
            "model,source,#polygons,#patches,stretch (GL),patch creation (s),patch unfolding (s),runs ok\n"
            "bunny,featureatlas,10000,7.5,0.250,2.00,2.50,2/2\n"
            "bunny,paper: bunny,10000,6,0.23,67,508,\n"
            "rabbit,featureatlas,,,,,,0/1\n"
            "torus,featureatlas,4608,2,0.123,0.25,0.50,1/1\n");
  const std::string latex = render_table(table, TableFormat::Latex);
  EXPECT_NE(latex.find("\\begin{tabular}{llrrrrrr}"), std::string::npos) << latex;
  EXPECT_NE(latex.find("model & source & \\#polygons & \\#patches"), std::string::npos) << latex;
  EXPECT_NE(latex.find("rabbit & featureatlas & -- & -- & -- & -- & -- & 0/1 \\\\"), std::string::npos)
      << latex;
  EXPECT_NE(latex.find("% timeout: rabbit.off|base|seed=1|rep=2"), std::string::npos) << latex;
}

TEST(ResultsTable, Table1WithVariantsShowsThePaperRowOncePerModel) {
  const std::vector<json> records = {record("bunny.obj", "a", 0, {10000, 6, 0.5, 1.1, 1, 2, 0.6, 0.05, 0.02}),
                                     record("bunny.obj", "b", 1, {10000, 4, 0.7, 1.2, 1, 2, 0.6, 0.05, 0.02}),
                                     record("torus.obj", "a", 2, {4608, 2, 0.1, 1.0, 1, 1, 0.5, 0.1, 0.05})};
  EXPECT_EQ(render_table(make_table1(records), TableFormat::Csv),
            "model,variant,source,#polygons,#patches,stretch (GL),patch creation (s),patch unfolding (s),runs ok\n"
            "bunny,a,featureatlas,10000,6,0.500,1.00,2.00,1/1\n"
            "bunny,b,featureatlas,10000,4,0.700,1.00,2.00,1/1\n"
            "bunny,,paper: bunny,10000,6,0.23,67,508,\n"
            "torus,a,featureatlas,4608,2,0.100,1.00,1.00,1/1\n");
}

TEST(ResultsTable, Table2ComparesTheTwoVariantsPerMesh) {
  const std::vector<json> records = {
      record("dragon.obj", "sander", 0, {20000, 20, 12.0, 1.25, 1, 2, 0.66, 0.11, 0.055}),
      record("dragon.obj", "green-lagrange", 1, {20000, 20, 0.8, 1.10, 1, 2, 0.68, 0.10, 0.05}),
      record("knot.obj", "sander", 2, {2880, 1, 2.0, 1.2, 1, 2, 0.5, 0.2, 0.1}),
  };
  const std::string expected =
      "| model | source | Sander stretch (S) | Sander stretch (GL) | GL stretch (S) | GL stretch (GL) | "
      "packing (S) | "
      "packing (GL) | image error 128 | image error 256 | runs ok |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
      "| dragon | featureatlas | 1.250 | 1.100 | 12.000 | 0.800 | 0.660 | 0.680 | 10.00% | 10.00% | 1/1 1/1 "
      "|\n"
      "| dragon | paper: dragon | 1.26 | 1.13 | 13.78 | 0.83 | 0.67 | 0.67 | 11.14% | 12.84% |  |\n"
      "\n"
      "- knot.obj: no runs of variant 'green-lagrange'; left out\n";
  Table table = make_table2(records, "sander", "green-lagrange");
  table.caption.clear();
  EXPECT_EQ(render_table(table, TableFormat::Markdown), expected);
}

TEST(ResultsTable, SummaryHasOneRowPerMeshAndVariant) {
  std::vector<json> records = table1_records();
  records[0]["peak_memory_mb"] = 100.0;
  records[1]["peak_memory_mb"] = 200.0;
  records[0]["report"]["seams"]["length_over_sqrt_area"] = 3.0;
  records[1]["report"]["seams"]["length_over_sqrt_area"] = 4.5;
  const Table table = make_summary_table(records);
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"bunny", "base", "7.5", "0.250", "1.020", "–", "0.650",
                                                     "–", "–", "3.75", "–", "150", "2/2"}));
  EXPECT_EQ(table.rows[1].back(), "0/1");
  EXPECT_EQ(table.notes.size(), 1u);
}

TEST(ResultsTable, PaperFiguresAsPublished) {
  ASSERT_EQ(paper_table1().size(), 12u);
  ASSERT_EQ(paper_table2().size(), 9u);
  const PaperTable1Row* buddha_large = paper_table1_row("buddha", 100000);
  ASSERT_NE(buddha_large, nullptr);
  EXPECT_EQ(buddha_large->model, "Buddha (large)");
  EXPECT_EQ(buddha_large->patch_unfolding_seconds, 168 * 60 + 43);
  EXPECT_EQ(paper_table1_row("buddha", 20000)->patches, 28);
  EXPECT_DOUBLE_EQ(paper_table2_row("buddha")->gl_stretch_sander, 26.80);
  EXPECT_EQ(paper_model_of("dinosaur_4k"), "dinosaur");
  EXPECT_EQ(paper_model_of("dino_48k"), "dinosaur");
  EXPECT_EQ(paper_model_of("Buddha"), "buddha");
  EXPECT_FALSE(paper_model_of("rabbit_lowpoly").has_value());  // a stand-in, not the paper's rabbit
}

TEST(ResultsFile, BadLinesNameTheFileAndLine) {
  testing::ScratchDir dir;
  testing::write_text(dir / "r.jsonl", "{\"run\": \"a\"}\n{\"run\": \"b\"}\n{\"run\": \"c\", \"st");
  EXPECT_THROW(read_results(dir / "r.jsonl"), InputError);
  const ResultsFile partial = read_results(dir / "r.jsonl", /*allow_truncated_end=*/true);
  EXPECT_EQ(partial.records.size(), 2u);
  EXPECT_TRUE(partial.truncated_last_line);
  testing::write_text(dir / "s.jsonl", "{\"run\": \"a\"}\nnot json\n{\"run\": \"b\"}\n");
  try {
    read_results(dir / "s.jsonl", true);
    FAIL() << "a bad line in the middle was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.jsonl:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_table_format("html"), ConfigError);
}

}  // namespace
}  // namespace fa
