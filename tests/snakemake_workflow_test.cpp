// bench/Snakefile run locally on a tiny suite: one job per run, merged results, rendered tables.
// Skipped where Debian's snakemake is not installed (scripts/deps.sh installs it under CI).

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/shapes.hpp"
#include "tests/harness_fixtures.hpp"

namespace fa {
namespace {

TEST(SnakemakeWorkflow, LocalRunFansOutAndMergesIntoTables) {
  if (std::system("command -v snakemake >/dev/null 2>&1") != 0) GTEST_SKIP() << "snakemake is not installed";
  testing::ScratchDir dir;
  testing::write_obj_file(shapes::icosphere(1), dir / "ball.obj");
  testing::write_obj_file(shapes::cube(2), dir / "box.obj");
  testing::write_text(dir / "tiny.yaml",
                      "config: " + testing::configs_dir() + "/baseline.yaml\n" +
                          "meshes: ['*.obj']\nseeds: [1, 2]\nset: {quality.image_error.enabled: false}\n");
  const std::string snakefile =
      (std::filesystem::path(FEATUREATLAS_DATA_DIR).parent_path() / "bench" / "Snakefile").string();
  const std::string command = "snakemake --quiet --cores 2 -s '" + snakefile + "' --directory '" +
                              dir.path().string() + "' --config experiment=tiny.yaml out=out featureatlas='" +
                              FEATUREATLAS_CLI + "' > '" + (dir / "snakemake.log") + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::read_text(dir / "snakemake.log");

  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(testing::read_jsonl(dir / ("out/runs/" + std::to_string(k) + ".jsonl")).size(), 1u) << k;
  const std::vector<nlohmann::json> merged = testing::read_jsonl(dir / "out/results.jsonl");
  ASSERT_EQ(merged.size(), 4u);
  for (size_t k = 0; k < merged.size(); ++k) {
    EXPECT_EQ(merged[k].at("index"), static_cast<int>(k));
    EXPECT_EQ(merged[k].at("status"), "ok") << merged[k].dump();
  }
  const std::string table = testing::read_text(dir / "out/table.md");
  EXPECT_NE(table.find("| ball | featureatlas | 80 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 2/2 |"), std::string::npos) << table;
  EXPECT_NE(testing::read_text(dir / "out/table.csv").find("box,featureatlas,"), std::string::npos);
  EXPECT_NE(testing::read_text(dir / "out/table.tex").find("\\begin{tabular}"), std::string::npos);
}

}  // namespace
}  // namespace fa
