#include "granet/network/network_part.hpp"

#include <climits>
#include <cstdint>

#include "granet/core/error.hpp"
#include "granet/network/grain_partition.hpp"
#include "granet/network/rank_agreement.hpp"
#include "network_building.hpp"

namespace granet::network {

std::vector<bool> find_rattlers(MPI_Comm comm, const std::vector<bool>& home, const std::vector<Contact>& contacts) {
  const std::size_t n = home.size();
  // Checked on every rank before the first exchange, so that a bad part fails all of them.
  int bad = n >= static_cast<std::size_t>(INT_MAX) ? 1 : 0;
  for (const Contact& c : contacts) {
    if (c.i >= n || c.j >= n || !(home[c.i] || home[c.j])) bad = 1;
  }
  int any_bad = 0;
  MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, comm);
  GRANET_REQUIRE(any_bad == 0, "find_rattlers: a rank's contacts must each touch one of its home grains (of " +
                                   std::to_string(n) + ", fewer than 2^31)");

  // Incidence of every grain the part's contacts name, home or not (CSR over the contacts).
  std::vector<std::size_t> start(n + 1, 0);
  for (const Contact& c : contacts) {
    ++start[c.i + 1];
    ++start[c.j + 1];
  }
  for (std::size_t k = 0; k < n; ++k) start[k + 1] += start[k];
  std::vector<std::size_t> incident(start[n]), fill(start.begin(), start.end() - 1);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    incident[fill[contacts[c].i]++] = c;
    incident[fill[contacts[c].j]++] = c;
  }
  // A home grain's degree is complete here: every contact it has is in the part.
  std::vector<std::size_t> degree(n, 0), queue;
  for (std::size_t k = 0; k < n; ++k) {
    if (!home[k]) continue;
    degree[k] = start[k + 1] - start[k];
    if (degree[k] < 2) queue.push_back(k);
  }
  std::vector<unsigned char> removed(n, 0), all_removed(n, 0);
  std::vector<bool> edge_removed(contacts.size(), false);
  // Grain k is gone: its contacts with it; home neighbours left with fewer than two are next.
  const auto drop = [&](std::size_t k) {
    for (std::size_t e = start[k]; e < start[k + 1]; ++e) {
      const std::size_t c = incident[e];
      if (edge_removed[c]) continue;
      edge_removed[c] = true;
      const std::size_t other = contacts[c].i == k ? contacts[c].j : contacts[c].i;
      if (home[other] && --degree[other] < 2 && !removed[other]) queue.push_back(other);
    }
  };
  while (true) {
    std::uint64_t removed_here = 0, removed_anywhere = 0;
    while (!queue.empty()) {
      const std::size_t k = queue.back();
      queue.pop_back();
      if (removed[k]) continue;
      removed[k] = 1;
      ++removed_here;
      drop(k);
    }
    // A round in which no rank removed a grain brings no news: the peel is done.
    MPI_Allreduce(&removed_here, &removed_anywhere, 1, MPI_UINT64_T, MPI_SUM, comm);
    if (removed_anywhere == 0) break;
    // Whole flags, one byte a grain: simple, and small beside the grains each rank holds; a
    // halo exchange would scale further.
    MPI_Allreduce(removed.data(), all_removed.data(), static_cast<int>(n), MPI_UNSIGNED_CHAR, MPI_MAX, comm);
    for (std::size_t k = 0; k < n; ++k) {
      if (all_removed[k] && !removed[k]) {
        removed[k] = 1;
        drop(k);
      }
    }
  }
  return std::vector<bool>(removed.begin(), removed.end());
}

std::function<std::vector<bool>(const Packing&)> stored_contacts_of_part(MPI_Comm comm) {
  int rank = 0, n_ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &n_ranks);
  return [rank, n_ranks](const Packing& packing) { return home_grains(spatial_order(packing), rank, n_ranks); };
}

ContactNetwork build_network_part(MPI_Comm comm, const Packing& packing) {
  ContactNetwork network;
  network.part.sum = [comm](double* values, int count) {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, comm);
  };
  network.part.max = [comm](double* values, int count) {
    MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_MAX, comm);
  };
  MPI_Comm_rank(comm, &network.part.rank);
  MPI_Comm_size(comm, &network.part.n_ranks);
  network.part.home = home_grains(spatial_order(packing), network.part.rank, network.part.n_ranks);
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
  unsigned long long stale = network.n_stale_stored_contacts, all_stale = 0;
  MPI_Allreduce(&stale, &all_stale, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  network.n_stale_stored_contacts = static_cast<std::size_t>(all_stale);
  network.is_rattler = find_rattlers(comm, network.part.home, network.contacts);
  set_backbone(network);
  return network;
}

}  // namespace granet::network
