#pragma once
// A packing read by each MPI rank in part (network/grain_part.hpp): its own grains and their
// halo, the stored contacts of its own grains, and the rank's part of the network built from
// them. For the commands whose network each rank holds in part (`moduli`), on two or more ranks.
#include "granet/core/packing_io.hpp"
#include "granet/network/contact_network.hpp"
#include "packing_options.hpp"
#include "state_checks.hpp"

namespace granet::apps {

struct PartRead {
  ReadResult read;                  ///< the held grains as the packing, with the state's record
  network::ContactNetwork network;  ///< this rank's part, in the held grains' indices
};

/// Whether to read the packing of `options` in parts: a granet HDF5 file, not given in memory,
/// for a network held in parts on two or more ranks. Collective (agreed).
bool reads_in_parts(const PackingOptions& options, NetworkHeld held, bool in_memory);

/// Reads state `options.state` of the file in parts and builds the part of the network (errors
/// name the file). Collective on MPI_COMM_WORLD.
PartRead read_in_parts(const PackingOptions& options);

}  // namespace granet::apps
