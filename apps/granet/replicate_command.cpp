#include "replicate_command.hpp"

#include <array>
#include <cstdio>
#include <iostream>

#include "granet/core/packing_io.hpp"
#include "granet/core/replicate.hpp"
#include "command_forms.hpp"
#include "packing_options.hpp"
#include "writable_outputs.hpp"

namespace granet::apps {
namespace {

struct ReplicateCommandOptions {
  PackingOptions packing;
  std::array<int, 3> times{1, 1, 1};
  std::string out;
};

/// The written file's description on rank 0 (null elsewhere); printed if `print`.
nlohmann::json run_replicate(ReplicateCommandOptions& o, bool root, const ReadResult* in_memory, bool print) {
  const ReadResult read = o.packing.read(in_memory);  // on every rank: the read is an agreed step
  if (!root) return nullptr;                          // one writer
  require_writable_outputs({{"--out", o.out}});
  if (print)
    for (const std::string& note : read.notes) std::cerr << "note: " << o.packing.path << ": " << note << '\n';
  PackingState state;
  state.packing = replicate(read.packing, o.times);
  const std::string times = std::to_string(o.times[0]) + "x" + std::to_string(o.times[1]) + "x" + std::to_string(o.times[2]);
  state.label = (read.label.empty() ? std::string("cell") : read.label) + " replicated " + times;
  // The cell's run record holds for every copy: the same forces, the same equilibrium.
  state.run_numbers = read.run_numbers;
  if (!read.equilibrium.empty()) state.run_texts["equilibrium"] = read.equilibrium;
  state.run_texts["replicated_from"] = o.packing.path;
  // granet HDF5: the one format that keeps the contacts' tangential state.
  write_granet_hdf5(o.out, std::vector<PackingState>{state});
  if (print)
    std::printf("%s: %zu grains (%s x %zu), %zu stored contacts\n", o.out.c_str(), state.packing.n_grains(),
                times.c_str(), read.packing.n_grains(), state.packing.contacts.size());
  return {{"out", o.out},
          {"times", o.times},
          {"grains", state.packing.n_grains()},
          {"cell_grains", read.packing.n_grains()},
          {"contacts", state.packing.contacts.size()}};
}

void declare_replicate_options(CLI::App& command, ReplicateCommandOptions& o) {
  o.packing.declare(command);
  command.add_option("--times", o.times, "Copies along the three cell vectors: n1 n2 n3")->required();
  command.add_option("--out", o.out, "Output granet HDF5 file")->required();
}

}  // namespace

void register_replicate_command(CLI::App& app, const MpiSession& mpi) {
  register_command(app, mpi, "replicate", "Repeat a periodic packing n1 x n2 x n3 times, contacts and forces included",
                   declare_replicate_options, run_replicate);
}

nlohmann::json replicate_json(const std::vector<std::string>& args, const ReadResult* in_memory) {
  return command_json("replicate", args, in_memory, declare_replicate_options, run_replicate);
}

}  // namespace granet::apps
