#include "granet/network/elastic_dofs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace granet::network {

ElasticDofs number_elastic_dofs(const Packing& packing, const ContactNetwork& network) {
  ElasticDofs dofs;
  std::vector<std::size_t> backbone;
  for (std::size_t k = 0; k < packing.n_grains(); ++k)
    if (!network.is_rattler[k]) backbone.push_back(k);
  // Sort by a coarse grid over fractional coordinates (about two diameters per bin),
  // lexicographically, then by index: a deterministic, spatially coherent order.
  const double mean_diameter =
      std::accumulate(packing.diameter.begin(), packing.diameter.end(), 0.0) / std::max<std::size_t>(1, packing.n_grains());
  const Eigen::Vector3d widths = packing.cell.widths();
  std::array<int, 3> bins;
  for (int d = 0; d < 3; ++d) bins[d] = std::max(1, static_cast<int>(widths[d] / (2.0 * mean_diameter)));
  auto key = [&](std::size_t k) {
    const Eigen::Vector3d s = packing.cell.to_fractional(packing.position[k]);
    std::array<long long, 4> key{};
    for (int d = 0; d < 3; ++d) key[d] = std::min(bins[d] - 1, std::max(0, static_cast<int>(s[d] * bins[d])));
    key[3] = static_cast<long long>(k);
    return key;
  };
  std::vector<std::array<long long, 4>> keys(packing.n_grains());
  for (std::size_t k : backbone) keys[k] = key(k);
  std::sort(backbone.begin(), backbone.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  dofs.grain_of_node = backbone;
  dofs.node_of_grain.assign(packing.n_grains(), -1);
  for (std::size_t node = 0; node < backbone.size(); ++node) dofs.node_of_grain[backbone[node]] = static_cast<long long>(node);
  return dofs;
}

std::size_t count_two_coordinated(const ContactNetwork& network, std::size_t n_grains) {
  std::vector<int> degree(n_grains, 0);
  for (std::size_t c : network.backbone) {
    ++degree[network.contacts[c].i];
    ++degree[network.contacts[c].j];
  }
  return static_cast<std::size_t>(std::count(degree.begin(), degree.end(), 2));
}

}  // namespace granet::network
