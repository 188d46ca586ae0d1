#pragma once
// The contact network of a packing a command has read, with its summary and the physical
// checks of network/physical_checks.hpp: failed checks are warnings on stderr (rank 0), and
// bad input on every rank under --strict.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/physical_checks.hpp"
#include "granet/network/state_summary.hpp"

namespace granet::apps {

struct CheckedNetwork {
  network::ContactNetwork network;
  network::StateSummary summary;
  std::vector<network::PhysicalCheck> checks;
};

/// How much of the network each rank holds.
enum class NetworkHeld {
  whole,  ///< every rank the whole network
  part    ///< each rank the contacts of its own grains (network_part.hpp; collective on MPI_COMM_WORLD)
};

/// For ReadOptions::keep_contacts_of: the stored contacts a rank needs to build the network as
/// `held` says; empty (all of them) for the whole network.
std::function<std::vector<bool>(const Packing&)> stored_contacts_for(NetworkHeld held);

/// Builds the network of `read` (a failure names `path`), summarizes and checks it. `warn`:
/// print the failed checks on stderr. `strict`: throw InputError if any failed. With `built`,
/// the network of `read` already built (a part read in parts, part_read.hpp), taken from it.
CheckedNetwork checked_network(const std::string& path, const ReadResult& read, bool strict, bool warn,
                               NetworkHeld held = NetworkHeld::whole, network::ContactNetwork* built = nullptr);

/// For a report line: "all passed", or "FAILED: name, name (see the warnings)".
std::string checks_line(const std::vector<network::PhysicalCheck>& checks);
/// For a CSV field: "passed", or the failed names joined by '+'.
std::string checks_field(const std::vector<network::PhysicalCheck>& checks);

/// {"passed": bool, "failed": [names], "list": [{name, passed, value, limit, advice}]}.
nlohmann::json checks_json(const std::vector<network::PhysicalCheck>& checks);

}  // namespace granet::apps
