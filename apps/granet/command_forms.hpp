#pragma once
// The two forms of each command: on the command line (registered with CLI11, printing), and as
// a function for other callers such as the Python module (its options parsed from argument
// tokens, returning the `--json` object). One declaration of the options and one `run` serve
// both, so the names, checks and defaults are the same everywhere.
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "mpi_session.hpp"
#include "root_result.hpp"

namespace granet::apps {

template <class Options>
using DeclareOptions = void (*)(CLI::App&, Options&);
/// A command's work: the report's JSON on rank 0 (null elsewhere), printed if `print`;
/// `in_memory`, if given, is the packing instead of the file the options name.
template <class Options>
using RunCommand = nlohmann::json (*)(Options&, bool root, const ReadResult* in_memory, bool print);

/// Parses `args` (as after the command's name) into `options` by `declare`'s options. A parse
/// error is an InputError naming the command.
template <class Options>
void parse_command_arguments(const std::string& command, const std::vector<std::string>& args, Options& options,
                             DeclareOptions<Options> declare) {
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

/// The command line's form: `granet NAME ...` runs `run` and prints.
template <class Options>
void register_command(CLI::App& app, const MpiSession& mpi, const std::string& name, const std::string& description,
                      DeclareOptions<Options> declare, RunCommand<Options> run) {
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(name, description);
  declare(*command, *options);
  command->callback([options, &mpi, run] { run(*options, mpi.is_root(), nullptr, true); });
}

/// The function's form: the JSON `granet NAME ARGS --json` would print, printing nothing.
template <class Options>
nlohmann::json command_json(const std::string& name, const std::vector<std::string>& args, const ReadResult* in_memory,
                            DeclareOptions<Options> declare, RunCommand<Options> run) {
  Options options;
  parse_command_arguments(name, args, options, declare);
  return run(options, is_root_rank(), in_memory, false);
}

}  // namespace granet::apps
