#pragma once
// Each subcommand lives in its own file and adds itself to the program through a static
// CommandRegistrar, so adding a command never touches main.cpp.

#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

namespace fa::cli {

//! A parsed subcommand: `run` is called after parsing if `app` was given on the command line.
struct Command {
  CLI::App* app = nullptr;
  std::function<void()> run;
};
//! Adds a subcommand (with its options) to the program and returns it.
using AddCommand = std::function<Command(CLI::App& program)>;

//! All subcommands, in registration order.
std::vector<AddCommand>& commands();

struct CommandRegistrar {
  explicit CommandRegistrar(AddCommand add) { commands().push_back(std::move(add)); }
};

//! Options every subcommand shares; parsed before the subcommand's callback runs.
struct GlobalOptions {
  int threads = 0;     //!< 0: all cores
  bool quiet = false;  //!< no progress output
};
GlobalOptions& global_options();

}  // namespace fa::cli
