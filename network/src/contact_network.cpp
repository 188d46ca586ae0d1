#include "granet/network/contact_network.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

#include "granet/core/cell_list.hpp"
#include "granet/core/error.hpp"
#include "granet/core/hertz_mindlin.hpp"
#include "granet/core/rattlers.hpp"
#include "network_building.hpp"

namespace granet::network {
namespace {

using ContactKey = std::tuple<std::size_t, std::size_t, int, int, int>;

ContactKey key_of(std::size_t i, std::size_t j, const Eigen::Vector3i& image) {
  return {i, j, image[0], image[1], image[2]};
}

std::string format_length(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g m", metres);
  return text;
}

/// "id 12" where the packing has ids, else "#3" (the 0-based index).
std::string grain_name(const Packing& packing, std::size_t k) {
  return k < packing.id.size() ? "id " + std::to_string(packing.id[k]) : "#" + std::to_string(k);
}

}  // namespace

std::vector<Contact> find_contacts(const Packing& packing, const std::vector<bool>* home) {
  std::vector<double> radius(packing.n_grains());
  for (std::size_t k = 0; k < radius.size(); ++k) radius[k] = 0.5 * packing.diameter[k];
  const std::vector<NearPair> pairs = find_near_pairs(packing.cell, packing.position, radius, 0.0, "cell", home);
  std::vector<Contact> contacts;
  contacts.reserve(pairs.size());  // at most one each: no doubling's slack held for the run
  for (const NearPair& pair : pairs) {
    const double distance = pair.branch.norm();
    const double overlap = radius[pair.i] + radius[pair.j] - distance;
    if (overlap <= 0.0) continue;
    // Centres closer than a millionth of the diameters: no contact normal is defined.
    GRANET_REQUIRE(distance > 1e-6 * (radius[pair.i] + radius[pair.j]),
                   "grains " + grain_name(packing, pair.i) + " and " + grain_name(packing, pair.j) +
                       " coincide (centres " + format_length(distance) + " apart, diameters " +
                       format_length(packing.diameter[pair.i]) + " and " + format_length(packing.diameter[pair.j]) +
                       "): remove one of them");
    Contact c;
    c.i = pair.i;
    c.j = pair.j;
    c.image = pair.image;
    c.branch = pair.branch;
    c.overlap = overlap;
    c.normal = c.branch / distance;
    c.contact_diameter = HertzMindlinLaw::contact_diameter(packing.diameter[pair.i], packing.diameter[pair.j]);
    contacts.push_back(c);
  }
  return contacts;  // in (i, j) order, as the pairs
}

std::vector<std::pair<std::size_t, std::size_t>> grain_pairs(const std::vector<Contact>& contacts) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  pairs.reserve(contacts.size());
  for (const Contact& c : contacts) pairs.emplace_back(c.i, c.j);
  return pairs;
}

std::vector<bool> find_rattlers(std::size_t n_grains, const std::vector<Contact>& contacts) {
  return granet::find_rattlers(n_grains, grain_pairs(contacts));
}

void add_forces(const Packing& packing, ContactNetwork& network) {
  const std::size_t nc = network.contacts.size();
  const HertzMindlinLaw law(packing.material);
  network.normal_force.resize(nc);
  network.tangential_force.assign(nc, Eigen::Vector3d::Zero());
  std::map<ContactKey, std::size_t> index;
  for (std::size_t c = 0; c < nc; ++c) {
    const Contact& contact = network.contacts[c];
    network.normal_force[c] = law.respond(contact.contact_diameter, contact.overlap).normal_force;
    index.emplace(key_of(contact.i, contact.j, contact.image), c);
  }
  network.n_stale_stored_contacts = 0;
  for (const StoredContact& stored : packing.contacts) {
    // A contact stored as (j, i) has the opposite image and the opposite force.
    const bool flipped = stored.i > stored.j;
    const auto key = flipped ? key_of(stored.j, stored.i, -stored.image) : key_of(stored.i, stored.j, stored.image);
    // A part finds every contact of its home grains: a stored contact of the lower grain
    // counts as stale on that grain's rank only.
    if (!network.is_home(std::get<0>(key)) && !network.is_home(std::get<1>(key))) continue;
    const auto found = index.find(key);
    if (found == index.end()) {
      if (network.is_home(std::get<0>(key))) ++network.n_stale_stored_contacts;
      continue;
    }
    network.tangential_force[found->second] = flipped ? Eigen::Vector3d(-stored.tangential_force) : stored.tangential_force;
  }
}

void set_backbone(ContactNetwork& network) {
  network.n_rattlers = static_cast<std::size_t>(std::count(network.is_rattler.begin(), network.is_rattler.end(), true));
  network.backbone.clear();
  for (std::size_t c = 0; c < network.contacts.size(); ++c) {
    if (!network.is_rattler[network.contacts[c].i] && !network.is_rattler[network.contacts[c].j]) {
      network.backbone.push_back(c);
    }
  }
}

void sum_over_parts(const ContactNetwork& network, double* values, int count) {
  if (network.is_part()) network.part.sum(values, count);
}

void max_over_parts(const ContactNetwork& network, double* values, int count) {
  if (network.is_part()) network.part.max(values, count);
}

ContactNetwork build_contact_network(const Packing& packing) {
  packing.require_every_stored_contact("the whole contact network");
  ContactNetwork network;
  network.contacts = find_contacts(packing);
  add_forces(packing, network);
  network.is_rattler = find_rattlers(packing.n_grains(), network.contacts);
  set_backbone(network);
  return network;
}

}  // namespace granet::network
