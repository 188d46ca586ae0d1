#include "granet/network/elastic_dofs.hpp"

#include <algorithm>

#include "granet/core/error.hpp"
#include "granet/network/dof_layout.hpp"
#include "granet/network/grain_partition.hpp"

namespace granet::network {

ElasticDofs number_elastic_dofs(const Packing& packing, const ContactNetwork& network) {
  ElasticDofs dofs;
  if (network.is_part() && network.part.n_ranks > 1) {
    // The ranks numbered their nodes together when the part was built.
    const NetworkPart& part = network.part;
    GRANET_ASSERT(part.node_of_grain.size() == packing.n_grains() &&
                      part.first_node_of_rank.size() == static_cast<std::size_t>(part.n_ranks) + 1,
                  "number_elastic_dofs: a part must be build_network_part's");
    dofs.node_of_grain = part.node_of_grain;
    dofs.first_node_of_rank = part.first_node_of_rank;
    dofs.first_held_node = part.first_node_of_rank[static_cast<std::size_t>(part.rank)];
    dofs.grain_of_node.resize(part.first_node_of_rank[static_cast<std::size_t>(part.rank) + 1] - dofs.first_held_node);
    for (std::size_t k = 0; k < packing.n_grains(); ++k)
      if (network.is_home(k) && dofs.node_of_grain[k] >= 0)
        dofs.grain_of_node[static_cast<std::size_t>(dofs.node_of_grain[k]) - dofs.first_held_node] = k;
    return dofs;
  }
  // The whole network, or a part on one rank (the same numbering, from its own rattler flags,
  // which spring_network may have changed).
  for (const std::size_t grain : spatial_order(packing))
    if (!network.is_rattler[grain]) dofs.grain_of_node.push_back(grain);
  dofs.node_of_grain.assign(packing.n_grains(), -1);
  for (std::size_t node = 0; node < dofs.grain_of_node.size(); ++node)
    dofs.node_of_grain[dofs.grain_of_node[node]] = static_cast<long long>(node);
  if (network.is_part()) dofs.first_node_of_rank = {0, dofs.grain_of_node.size()};
  return dofs;
}

std::size_t count_two_coordinated(const ContactNetwork& network, std::size_t n_grains) {
  std::vector<int> degree(n_grains, 0);
  for (std::size_t c : network.backbone) {
    ++degree[network.contacts[c].i];
    ++degree[network.contacts[c].j];
  }
  std::size_t count = 0;
  for (std::size_t k = 0; k < n_grains; ++k) count += degree[k] == 2 && network.is_home(k) ? 1 : 0;
  return count;
}

}  // namespace granet::network
