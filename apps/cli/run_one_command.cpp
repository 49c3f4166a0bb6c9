// `featureatlas run-one EXPERIMENT RUN_ID --out FILE [--time-limit S] [--memory-limit MB]`
// (hidden): the child process of `bench`. Runs one run of an experiment and writes the atlas
// report as JSON. Kept as a subcommand of the same binary so that the parent can measure its peak
// memory on its own and kill it should it not stop by itself at its limits (run_guard.hpp).

#include <fstream>
#include <memory>

#include "apps/cli/command.hpp"
#include "apps/cli/run_guard.hpp"
#include "apps/pipeline/experiment.hpp"
#include "apps/pipeline/pipeline.hpp"
#include "core/errors.hpp"

namespace fa::cli {
namespace {

struct RunOneArguments {
  std::string experiment;
  std::string run_id;
  std::string out;
  RunLimits limits;
};

void run_one(const RunOneArguments& arguments) {
  const Experiment experiment = load_experiment(arguments.experiment);
  for (const ExperimentRun& run : expand_runs(experiment)) {
    if (run.id != arguments.run_id) continue;
    UnwrapOptions options;
    options.config = run_config(experiment, run);
    options.seed = run.seed;
    // The limits stop the run at its next progress report, with exit code 3 (as unwrap's).
    RunGuard guard(arguments.limits, run.mesh);
    Progress progress([&](std::string_view stage, double) { guard.check(stage); });
    Atlas atlas;
    try {
      atlas = unwrap_file(run.mesh, options, progress);
    } catch (const CancelledError&) {
      guard.stopped();
    }
    std::ofstream out(arguments.out);
    out << nlohmann::json{{"report", atlas.report}}.dump() << "\n";
    if (!out) throw InputError(arguments.out + ": cannot write the run's report");
    return;
  }
  throw ConfigError(arguments.experiment + ": no run with id '" + arguments.run_id + "'");
}

const CommandRegistrar registrar([](CLI::App& program) {
  auto arguments = std::make_shared<RunOneArguments>();
  Command command;
  command.app = program.add_subcommand("run-one", "Run one run of an experiment (used by bench)");
  command.app->group("");  // hidden from --help: an implementation detail of `bench`
  command.app->add_option("experiment", arguments->experiment, "experiment YAML file")->required();
  command.app->add_option("run", arguments->run_id, "run id as listed by bench --list")->required();
  command.app->add_option("--out", arguments->out, "where to write the report JSON")->required();
  command.app->add_option("--time-limit", arguments->limits.time_limit_seconds, "as unwrap's (0: none)")
      ->check(CLI::NonNegativeNumber);
  command.app->add_option("--memory-limit", arguments->limits.memory_limit_mb, "as unwrap's (0: none)")
      ->check(CLI::NonNegativeNumber);
  command.run = [arguments] { run_one(*arguments); };
  return command;
});

}  // namespace
}  // namespace fa::cli
