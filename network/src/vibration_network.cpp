#include "granet/network/vibration_network.hpp"

#include <algorithm>
#include <cmath>

#include "granet/core/error.hpp"
#include "granet/core/grain_inertia.hpp"

namespace granet::network {

SpringSet parse_spring_set(const std::string& name) {
  if (name == "backbone") return SpringSet::backbone;
  if (name == "all") return SpringSet::all;
  throw InputError("spring set: unknown name '" + name + "' (expected backbone or all)");
}

std::string spring_set_name(SpringSet set) { return set == SpringSet::backbone ? "backbone" : "all"; }

ContactNetwork spring_network(const ContactNetwork& network, SpringSet set) {
  ContactNetwork springs = network;
  if (set == SpringSet::backbone) return springs;
  // The springless grains below are found from every contact: the whole network's.
  GRANET_ASSERT(network.holds_every_contact(), "spring_network: needs the whole network, not a part");
  const std::size_t n = network.is_rattler.size();
  springs.backbone.resize(network.contacts.size());
  for (std::size_t c = 0; c < network.contacts.size(); ++c) springs.backbone[c] = c;
  // Every contact is a spring: only the isolated grains, which touch nothing, are springless.
  std::vector<bool> touched(n, false);
  for (const Contact& c : network.contacts) touched[c.i] = touched[c.j] = true;
  for (std::size_t k = 0; k < n; ++k) springs.is_rattler[k] = !touched[k];
  springs.n_rattlers = static_cast<std::size_t>(std::count(touched.begin(), touched.end(), false));
  return springs;
}

std::vector<double> coordinate_scale(const Packing& packing, const ElasticDofs& dofs, const VibrationOptions& options) {
  const int per_grain = dofs_per_grain(options.frictionless);
  std::vector<double> scale(dofs.n_nodes() * per_grain, 1.0);
  if (!options.mass_weighted) return scale;
  for (std::size_t node = 0; node < dofs.n_nodes(); ++node) {
    const std::size_t g = dofs.grain_of_node[node];
    const double mass = grain_mass(packing.diameter[g], packing.material.density);
    const double m = std::sqrt(mass), i = std::sqrt(grain_moment_of_inertia(mass, packing.diameter[g]));
    for (int k = 0; k < per_grain; ++k) scale[node * per_grain + k] = k < 3 ? m : i;
  }
  return scale;
}

}  // namespace granet::network
