// `featureatlas table results.jsonl... --format markdown|csv|latex [--layout table1|table2|summary|
// compare --baseline VARIANT]`: renders suite results as the paper's Table I or II, with the
// paper's figures beside ours, or every variant against a baseline with statistics.

#include <fstream>
#include <iostream>
#include <memory>

#include "apps/cli/command.hpp"
#include "apps/pipeline/compare_table.hpp"
#include "apps/pipeline/results_file.hpp"
#include "apps/pipeline/results_table.hpp"
#include "core/errors.hpp"

namespace fa::cli {
namespace {

struct TableArguments {
  std::vector<std::string> results;
  std::string format = "markdown";
  std::string layout;  //!< empty: the layout the experiment names, else table1
  std::string sander = "sander";
  std::string green_lagrange = "green-lagrange";
  std::string baseline;  //!< compare: the variant the others are paired with
  std::string spread = "min-max";
  std::string out;
};

//! The layout every record's experiment asks for, if they agree and name one.
std::string layout_of(const std::vector<nlohmann::json>& records) {
  std::string layout;
  for (const nlohmann::json& record : records) {
    const std::string wanted = record.value("layout", "");
    if (wanted.empty() || (!layout.empty() && wanted != layout)) return "table1";
    layout = wanted;
  }
  return layout.empty() ? "table1" : layout;
}

void table(const TableArguments& arguments) {
  const TableFormat format = parse_table_format(arguments.format);
  const std::vector<nlohmann::json> records = read_results(arguments.results);
  if (records.empty()) throw InputError(arguments.results.front() + ": no results");
  const std::string layout = arguments.layout.empty() ? layout_of(records) : arguments.layout;
  if (layout != "compare" && !arguments.baseline.empty())
    throw ConfigError("--baseline is for --layout compare (the layout is " + layout + ")");
  Table rendered;
  std::string text;
  if (layout == "compare") {
    if (arguments.baseline.empty()) throw ConfigError("--layout compare needs --baseline VARIANT");
    text = render_tables(make_compare_tables(records, {arguments.baseline, parse_spread(arguments.spread)}), format);
  } else if (layout == "table1") {
    rendered = make_table1(records);
  } else if (layout == "table2") {
    rendered = make_table2(records, arguments.sander, arguments.green_lagrange);
  } else if (layout == "summary") {
    rendered = make_summary_table(records);
  } else {
    throw ConfigError("table layout '" + layout + "': expected table1, table2, summary or compare");
  }
  if (layout != "compare") text = render_table(rendered, format);
  if (arguments.out.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(arguments.out);
  out << text;
  if (!out) throw InputError(arguments.out + ": cannot write the table");
}

const CommandRegistrar registrar([](CLI::App& program) {
  auto arguments = std::make_shared<TableArguments>();
  Command command;
  command.app = program.add_subcommand("table", "Render bench results as the paper's Table I or II");
  CLI::App& app = *command.app;
  app.add_option("results", arguments->results,
                 "results files (JSON Lines) written by bench; shards may be given together")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--format", arguments->format, "markdown, csv or latex")->capture_default_str();
  app.add_option(
      "--layout", arguments->layout,
      "table1, table2, summary (PEERS.md's figures) or compare (every variant against --baseline, "
      "medians over seeds, Wilcoxon test across meshes); default: the experiment's 'layout', else table1");
  app.add_option("--sander", arguments->sander, "table2: the variant optimized with Sander's metric")
      ->capture_default_str();
  app.add_option("--gl", arguments->green_lagrange, "table2: the variant optimized with Green-Lagrange")
      ->capture_default_str();
  app.add_option("--baseline", arguments->baseline, "compare: the variant every other is paired with");
  app.add_option("--spread", arguments->spread,
                 "compare: min-max, or bootstrap (95 % interval of the median, 2000 resamples, seed 1)")
      ->capture_default_str();
  app.add_option("-o,--out", arguments->out, "write the table here instead of stdout");
  command.run = [arguments] { table(*arguments); };
  return command;
});

}  // namespace
}  // namespace fa::cli
