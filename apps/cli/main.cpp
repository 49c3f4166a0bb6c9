// featureatlas: the command-line program. Subcommands register themselves (command.hpp).

#include <iostream>
#include <memory>

#include <tbb/global_control.h>

#include "apps/cli/command.hpp"
#include "apps/pipeline/builtin.hpp"
#include "core/allocator.hpp"
#include "core/errors.hpp"
#include "solvers/optimize/serial_blas.hpp"

namespace fa::cli {

std::vector<AddCommand>& commands() {
  static std::vector<AddCommand> list;
  return list;
}

GlobalOptions& global_options() {
  static GlobalOptions options;
  return options;
}

}  // namespace fa::cli

int main(int argc, char** argv) {
  using namespace fa::cli;
  fa::keep_freed_memory_for_reuse();
  fa::register_builtin_plugins();

  CLI::App app{"featureatlas: texture atlases for triangle meshes by feature-based segmentation\n"
               "(Zhang, Mischaikow & Turk, ACM TOG 2005)."};
  app.set_version_flag("--version", std::string("featureatlas ") + FEATUREATLAS_VERSION + " (BLAS: " +
                                        fa::blas_library() + ")");
  app.require_subcommand(1);
  app.fallthrough();
  app.add_option("--threads", global_options().threads, "worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet", global_options().quiet, "no progress output on stderr");

  std::vector<Command> parsed;
  for (const AddCommand& add : commands()) parsed.push_back(add(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    std::unique_ptr<tbb::global_control> thread_limit;
    if (global_options().threads > 0)
      thread_limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                           global_options().threads);
    for (const Command& command : parsed)
      if (command.app->parsed()) command.run();
  } catch (const fa::ResourceLimitError& e) {
    std::cerr << "featureatlas: error: " << e.what() << "\n";
    return 3;
  } catch (const fa::Error& e) {
    std::cerr << "featureatlas: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "featureatlas: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
