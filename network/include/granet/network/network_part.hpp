#pragma once
// A rank's part of the contact network: the contacts that touch its home grains
// (grain_partition.hpp), from which the ranks together find what the whole network gives.
// Each rank holds only its part of the contacts, stored ones included, and either every grain
// (a packing read whole) or its own and their halo (grain_part.hpp). MPI, no Trilinos.
#include <functional>
#include <vector>

#include <mpi.h>

#include "granet/network/contact_network.hpp"

namespace granet::network {
struct GrainPart;
}

namespace granet::network {

/// The rattlers of the whole packing, the same flags on every rank as find_rattlers on every
/// contact, from each rank's `home` flags and `contacts`: every contact that touches one of its
/// home grains (find_contacts with that home set), the home sets of the ranks covering every
/// grain once. Each rank peels its home grains as far as it can, then the ranks exchange
/// which grains they removed, until a round removes none. Collective on `comm`; a contact
/// touching no home grain throws InputError on every rank.
std::vector<bool> find_rattlers(MPI_Comm comm, const std::vector<bool>& home, const std::vector<Contact>& contacts);

/// For ReadOptions::keep_contacts_of: the grains whose stored contacts this rank's part needs
/// (its home grains), so that it reads only those; empty (keep all) on one rank. Not collective.
std::function<std::vector<bool>(const Packing&)> stored_contacts_of_part(MPI_Comm comm);

/// This rank's part of the network of `packing`, whose grains every rank holds: the contacts of
/// its home grains (block `rank` of spatial_order) with their forces, and of the whole network
/// the rattlers, their count and the stale stored contacts. On one rank, the whole network (a
/// part with every grain home). `packing` may hold only this rank's stored contacts (read with
/// stored_contacts_of_part). Collective; an error on one rank (coinciding grains, a cell too
/// small, the stored contacts of another part) is thrown on every rank.
ContactNetwork build_network_part(MPI_Comm comm, const Packing& packing);

/// This rank's part of the network from the grains it holds (read_grain_part, with the stored
/// contacts of its home grains read by read_stored_contacts_of_part when the file has them):
/// the contacts of its home grains in the held grains' indices (GrainPart::global gives each
/// one's index in the whole packing) with their forces, the rattler flags of the held grains
/// (its home grains peeled here, its halo's from their owners), and of the whole network the
/// counts of rattlers and stale stored contacts. The part's grains are `grains.packing`, which
/// goes with the network wherever a packing does. Collective; an error on one rank is thrown on
/// every rank.
ContactNetwork build_network_part(MPI_Comm comm, const GrainPart& grains);

}  // namespace granet::network
