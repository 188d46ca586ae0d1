#include "granet/network/network_part.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>

#include "granet/core/error.hpp"
#include "granet/core/rattlers.hpp"
#include "granet/network/grain_part.hpp"
#include "granet/network/grain_partition.hpp"
#include "granet/network/rank_agreement.hpp"
#include "network_building.hpp"

namespace granet::network {

namespace {

/// The peel's exchange over `comm`: removals counted over the ranks, flags merged by `merge`.
/// Checked first on every rank, so that a bad part fails all of them: each contact touches a
/// home grain of the `n` (fewer than 2^31).
PeelExchange checked_exchange(MPI_Comm comm, std::size_t n, const std::vector<bool>& home,
                              const std::vector<Contact>& contacts,
                              std::function<void(std::vector<unsigned char>&)> merge) {
  int bad = n >= static_cast<std::size_t>(INT_MAX) ? 1 : 0;
  for (const Contact& c : contacts) {
    if (c.i >= n || c.j >= n || !(home[c.i] || home[c.j])) bad = 1;
  }
  int any_bad = 0;
  MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, comm);
  GRANET_REQUIRE(any_bad == 0, "find_rattlers: a rank's contacts must each touch one of its home grains (of " +
                                   std::to_string(n) + ", fewer than 2^31)");
  PeelExchange exchange;
  exchange.sum = [comm](std::uint64_t here) {
    std::uint64_t anywhere = 0;
    MPI_Allreduce(&here, &anywhere, 1, MPI_UINT64_T, MPI_SUM, comm);
    return anywhere;
  };
  exchange.merge = std::move(merge);
  return exchange;
}

/// A part's collectives and place among the ranks of `comm`.
NetworkPart part_over(MPI_Comm comm) {
  NetworkPart part;
  part.sum = [comm](double* values, int count) {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, comm);
  };
  part.max = [comm](double* values, int count) {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_MAX, comm);
  };
  MPI_Comm_rank(comm, &part.rank);
  MPI_Comm_size(comm, &part.n_ranks);
  return part;
}

/// The part's node numbering (NetworkPart): its home backbone grains, `home_order` listing its
/// home grains in the spatial order, numbered after the other ranks' in rank order; then
/// `complete` gives the other held grains their owners' numbers (collective).
void number_nodes(MPI_Comm comm, ContactNetwork& network, std::size_t n_held, const std::vector<std::size_t>& home_order,
                  const std::function<void(std::vector<long long>&)>& complete) {
  NetworkPart& part = network.part;
  unsigned long long mine = 0;
  for (std::size_t k : home_order) mine += network.is_rattler[k] ? 0 : 1;
  std::vector<unsigned long long> counts(static_cast<std::size_t>(part.n_ranks));
  MPI_Allgather(&mine, 1, MPI_UNSIGNED_LONG_LONG, counts.data(), 1, MPI_UNSIGNED_LONG_LONG, comm);
  part.first_node_of_rank.assign(counts.size() + 1, 0);
  for (std::size_t r = 0; r < counts.size(); ++r) part.first_node_of_rank[r + 1] = part.first_node_of_rank[r] + counts[r];
  part.node_of_grain.assign(n_held, -1);
  long long next = static_cast<long long>(part.first_node_of_rank[static_cast<std::size_t>(part.rank)]);
  for (std::size_t k : home_order)
    if (!network.is_rattler[k]) part.node_of_grain[k] = next++;
  complete(part.node_of_grain);
}

std::size_t summed(MPI_Comm comm, std::size_t value) {
  unsigned long long here = value, all = 0;
  MPI_Allreduce(&here, &all, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  return static_cast<std::size_t>(all);
}

}  // namespace

std::vector<bool> find_rattlers(MPI_Comm comm, const std::vector<bool>& home, const std::vector<Contact>& contacts) {
  const std::size_t n = home.size();
  // Whole flags, one byte a grain, merged by maximum: for parts whose grains are whole.
  const PeelExchange exchange = checked_exchange(comm, n, home, contacts, [comm](std::vector<unsigned char>& removed) {
    MPI_Allreduce(MPI_IN_PLACE, removed.data(), static_cast<int>(removed.size()), MPI_UNSIGNED_CHAR, MPI_MAX, comm);
  });
  return granet::find_rattlers(n, grain_pairs(contacts), home, &exchange);
}

std::function<std::vector<bool>(const Packing&)> stored_contacts_of_part(MPI_Comm comm) {
  int rank = 0, n_ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &n_ranks);
  // One rank's part is the whole network: it keeps every stored contact, and the packing stays whole.
  if (n_ranks == 1) return {};
  return [rank, n_ranks](const Packing& packing) { return home_grains(spatial_order(packing), rank, n_ranks); };
}

ContactNetwork build_network_part(MPI_Comm comm, const Packing& packing) {
  ContactNetwork network;
  network.part = part_over(comm);
  const std::vector<std::size_t> order = spatial_order(packing);
  network.part.home = home_grains(order, network.part.rank, network.part.n_ranks);
  agreed_step(comm, [&] {
    if (!packing.holds_every_stored_contact()) {
      // Read for a part (stored_contacts_of_part): it must be this rank's, or forces are lost.
      for (std::size_t k = 0; k < packing.n_grains(); ++k)
        GRANET_REQUIRE(!network.part.home[k] || packing.contacts_kept_for[k],
                       "the packing was read with the stored contacts of another part (grain " +
                           std::to_string(k) + " is home here but its contacts were not kept)");
    }
    network.contacts = find_contacts(packing, &network.part.home);
    add_forces(packing, network);
  });
  network.n_stale_stored_contacts = summed(comm, network.n_stale_stored_contacts);
  network.is_rattler = find_rattlers(comm, network.part.home, network.contacts);
  set_backbone(network);
  std::vector<std::size_t> home_order;
  for (std::size_t k : order)
    if (network.part.home[k]) home_order.push_back(k);
  // Every grain is held: the owners' numbers merged by maximum over the whole array.
  number_nodes(comm, network, packing.n_grains(), home_order, [comm](std::vector<long long>& node) {
    MPI_Allreduce(MPI_IN_PLACE, node.data(), static_cast<int>(node.size()), MPI_LONG_LONG, MPI_MAX, comm);
  });
  return network;
}

ContactNetwork build_network_part(MPI_Comm comm, const GrainPart& grains) {
  ContactNetwork network;
  network.part = part_over(comm);
  network.part.home = grains.home;
  const Packing& held = grains.packing;
  agreed_step(comm, [&] {
    GRANET_REQUIRE(!held.has_contacts || held.contacts_kept_for == grains.home,
                   "the part's stored contacts were not read for its home grains (read_stored_contacts_of_part)");
    network.contacts = find_contacts(held, &network.part.home);
    add_forces(held, network);
  });
  network.n_stale_stored_contacts = summed(comm, network.n_stale_stored_contacts + grains.n_far_stored_contacts);
  // The halo grains' removals come from their owners.
  const PeelExchange exchange = checked_exchange(comm, grains.n_held(), grains.home, network.contacts,
                                                 [comm, &grains](std::vector<unsigned char>& removed) {
                                                   exchange_halo(comm, grains, removed);
                                                 });
  network.is_rattler = granet::find_rattlers(grains.n_held(), grain_pairs(network.contacts), grains.home, &exchange);
  set_backbone(network);
  // Of the whole network: each rattler counted by its owner.
  std::size_t home_rattlers = 0;
  for (std::size_t k = 0; k < grains.n_held(); ++k) home_rattlers += grains.home[k] && network.is_rattler[k] ? 1 : 0;
  network.n_rattlers = summed(comm, home_rattlers);
  network.part.n_whole_grains = grains.n_grains;
  // The home grains in the whole packing's spatial order: by bin, then by index (the held
  // grains' order is the whole packing's).
  const SpatialBins bins(held.cell, grains.largest_diameter);
  std::vector<std::pair<long long, std::size_t>> keyed;
  for (std::size_t k = 0; k < grains.n_held(); ++k)
    if (grains.home[k]) keyed.emplace_back(bins.bin_of(held.cell, held.position[k]), k);
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> home_order;
  home_order.reserve(keyed.size());
  for (const auto& [bin, local] : keyed) home_order.push_back(local);
  number_nodes(comm, network, grains.n_held(), home_order,
               [comm, &grains](std::vector<long long>& node) { exchange_halo(comm, grains, node); });
  return network;
}

}  // namespace granet::network
