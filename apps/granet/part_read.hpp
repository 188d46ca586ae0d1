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
  bool built = false;               ///< whether `network` was built (read in parts)
  /// The network to pass to analyse (null when it builds the network itself).
  network::ContactNetwork* built_network() { return built ? &network : nullptr; }
};

/// The packing of `options` for a network held as `held`: read in parts, its network part
/// built, when it is a granet HDF5 file not given `in_memory` and held in parts on two or more
/// ranks; otherwise read as PackingOptions::read reads it. Collective on MPI_COMM_WORLD.
PartRead read_for_network(const PackingOptions& options, NetworkHeld held, const ReadResult* in_memory = nullptr);

}  // namespace granet::apps
