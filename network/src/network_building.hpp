#pragma once
// Private to network/: the steps build_contact_network and build_network_part share.
#include <utility>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"

namespace granet::network {

/// The forces of `network.contacts` (find_contacts' list, or a part of it): Hertz F_N, and the
/// stored F_T matched by grains and image. Counts in n_stale_stored_contacts the stored
/// contacts of the lower grains `network.is_home` names that no longer overlap.
void add_forces(const Packing& packing, ContactNetwork& network);

/// The contacts as grain pairs, as core's peel (core/rattlers.hpp) takes them.
std::vector<std::pair<std::size_t, std::size_t>> grain_pairs(const std::vector<Contact>& contacts);

/// From `network.is_rattler`: the backbone (the contacts between non-rattlers) and n_rattlers.
void set_backbone(ContactNetwork& network);

}  // namespace granet::network
