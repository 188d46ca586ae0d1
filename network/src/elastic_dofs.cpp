#include "granet/network/elastic_dofs.hpp"

#include <algorithm>

#include "granet/network/dof_layout.hpp"
#include "granet/network/grain_partition.hpp"

namespace granet::network {

ElasticDofs number_elastic_dofs(const Packing& packing, const ContactNetwork& network) {
  ElasticDofs dofs;
  const std::vector<std::size_t> order = spatial_order(packing);
  // A part's ranks own the nodes of their home grains: blocks of the order.
  std::vector<std::size_t> first_grain;
  if (network.is_part()) first_grain = even_blocks(order.size(), network.part.n_ranks);
  for (std::size_t position = 0, rank = 0; position <= order.size(); ++position) {
    while (rank < first_grain.size() && first_grain[rank] == position) {
      dofs.first_node_of_rank.push_back(dofs.grain_of_node.size());
      ++rank;
    }
    if (position < order.size() && !network.is_rattler[order[position]]) dofs.grain_of_node.push_back(order[position]);
  }
  dofs.node_of_grain.assign(packing.n_grains(), -1);
  for (std::size_t node = 0; node < dofs.grain_of_node.size(); ++node)
    dofs.node_of_grain[dofs.grain_of_node[node]] = static_cast<long long>(node);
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
