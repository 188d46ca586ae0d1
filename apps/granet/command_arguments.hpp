#pragma once
// A command's options filled from argument tokens exactly as on the command line, for callers
// other than main (the Python module): one declaration of each option, so the same names,
// checks and defaults everywhere.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "granet/core/error.hpp"

namespace granet::apps {

/// Declares `command`'s options on `declare`'s subcommand and parses `args` (without the
/// command's name) into `options`. A parse error is an InputError naming the command.
template <class Options>
void parse_command_arguments(const std::string& command, const std::vector<std::string>& args, Options& options,
                             void (*declare)(CLI::App&, Options&)) {
  CLI::App app;
  CLI::App* sub = app.add_subcommand(command);
  declare(*sub, options);
  std::vector<std::string> reversed{args.rbegin(), args.rend()};  // CLI11 takes them last first
  reversed.push_back(command);
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw InputError(command + ": " + e.what());
  }
}

}  // namespace granet::apps
