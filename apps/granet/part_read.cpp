#include "part_read.hpp"

#include <mpi.h>

#include <filesystem>

#include "granet/core/error.hpp"
#include "granet/network/grain_part.hpp"
#include "granet/network/network_part.hpp"
#include "mpi_session.hpp"

namespace granet::apps {

namespace {

/// Whether to read in parts: a granet HDF5 file, not in memory, its network held in parts on
/// two or more ranks. Collective (agreed).
bool reads_in_parts(const PackingOptions& options, NetworkHeld held, bool in_memory) {
  int n_ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n_ranks);
  if (in_memory || held != NetworkHeld::part || n_ranks < 2) return false;
  return agreed([&] {
    // A file that is not there is the whole read's to report.
    if (!std::filesystem::is_regular_file(options.path)) return false;
    const ReadOptions read = options.read_options();
    if (read.format != PackingFormat::automatic) return read.format == PackingFormat::granet_hdf5;
    return detect_format(options.path) == PackingFormat::granet_hdf5;
  });
}

/// Reads state `options.state` of the file in parts and builds the part of the network (errors
/// name the file).
PartRead read_in_parts(const PackingOptions& options) {
  PartRead out;
  out.built = true;
  // The state's record (label, run/ attributes), without its grains.
  const PackingState record = agreed([&] { return read_granet_hdf5_grain_rows(options.path, options.state, 0, 0); });
  std::size_t wrapped = 0;
  network::GrainPart grains = network::read_grain_part(MPI_COMM_WORLD, options.path, options.state, options.material, &wrapped);
  network::read_stored_contacts_of_part(MPI_COMM_WORLD, options.path, options.state, grains);
  try {
    out.network = network::build_network_part(MPI_COMM_WORLD, grains);
  } catch (const InputError& e) {
    throw InputError(options.path + ": " + e.what());  // as checked_network names it
  }
  out.read.packing = std::move(grains.packing);
  out.read.format = PackingFormat::granet_hdf5;
  out.read.label = record.label;
  const auto equilibrium = record.run_texts.find("equilibrium");
  if (equilibrium != record.run_texts.end()) out.read.equilibrium = equilibrium->second;
  out.read.run_numbers = record.run_numbers;
  if (wrapped > 0) out.read.notes.push_back(std::to_string(wrapped) + " grain(s) outside the cell were wrapped into it");
  return out;
}

}  // namespace

PartRead read_for_network(const PackingOptions& options, NetworkHeld held, const ReadResult* in_memory) {
  if (reads_in_parts(options, held, in_memory != nullptr)) return read_in_parts(options);
  PartRead out;
  out.read = options.read(in_memory);
  return out;
}

}  // namespace granet::apps
