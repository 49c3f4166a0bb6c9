// `featureatlas plugins`: lists every registered plug-in by interface, with its description.

#include <iostream>

#include "apps/cli/command.hpp"
#include "segmenters/segmenter.hpp"
#include "solvers/pack/packer.hpp"
#include "solvers/unfold/parameterizer.hpp"

namespace fa::cli {
namespace {

template <class Interface>
void list(const char* kind) {
  const auto& registry = Registry<Interface>::instance();
  std::cout << kind << ":\n";
  for (const std::string& name : registry.names())
    std::cout << "  " << name << "  " << registry.description(name) << "\n";
}

const CommandRegistrar registrar([](CLI::App& program) {
  Command command;
  command.app = program.add_subcommand("plugins", "List the registered segmenters, parameterizers and packers");
  command.run = [] {
    list<Segmenter>("segmenters");
    list<Parameterizer>("parameterizers");
    list<Packer>("packers");
  };
  return command;
});

}  // namespace
}  // namespace fa::cli
