#include "replicate_command.hpp"

#include <array>
#include <cstdio>
#include <iostream>
#include <memory>

#include "granet/core/packing_io.hpp"
#include "granet/core/replicate.hpp"
#include "packing_options.hpp"

namespace granet::apps {
namespace {

struct ReplicateCommandOptions {
  PackingOptions packing;
  std::array<int, 3> times{1, 1, 1};
  std::string out;
};

void run_replicate(const ReplicateCommandOptions& o, const MpiSession& mpi) {
  if (!mpi.is_root()) return;  // one writer
  const ReadResult read = read_packing(o.packing.path, o.packing.read_options());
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
  std::printf("%s: %zu grains (%s x %zu), %zu stored contacts\n", o.out.c_str(), state.packing.n_grains(), times.c_str(),
              read.packing.n_grains(), state.packing.contacts.size());
}

}  // namespace

void register_replicate_command(CLI::App& app, const MpiSession& mpi) {
  auto o = std::make_shared<ReplicateCommandOptions>();
  CLI::App* command = app.add_subcommand("replicate", "Repeat a periodic packing n1 x n2 x n3 times, contacts and forces included");
  o->packing.declare(*command);
  command->add_option("--times", o->times, "Copies along the three cell vectors: n1 n2 n3")->required();
  command->add_option("--out", o->out, "Output granet HDF5 file")->required();
  command->callback([o, &mpi] { run_replicate(*o, mpi); });
}

}  // namespace granet::apps
