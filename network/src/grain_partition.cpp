#include "granet/network/grain_partition.hpp"

#include <algorithm>
#include <array>
#include <numeric>

#include "granet/core/error.hpp"
#include "granet/network/dof_layout.hpp"

namespace granet::network {

std::vector<std::size_t> spatial_order(const Packing& packing) {
  const std::size_t n = packing.n_grains();
  const double mean_diameter = std::accumulate(packing.diameter.begin(), packing.diameter.end(), 0.0) /
                               static_cast<double>(std::max<std::size_t>(1, n));
  const Eigen::Vector3d widths = packing.cell.widths();
  std::array<int, 3> bins;
  for (int d = 0; d < 3; ++d) bins[d] = std::max(1, static_cast<int>(widths[d] / (2.0 * mean_diameter)));
  std::vector<std::array<long long, 4>> keys(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d s = packing.cell.to_fractional(packing.position[k]);
    for (int d = 0; d < 3; ++d) keys[k][d] = std::min(bins[d] - 1, std::max(0, static_cast<int>(s[d] * bins[d])));
    keys[k][3] = static_cast<long long>(k);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  return order;
}

std::vector<bool> home_grains(const std::vector<std::size_t>& order, int rank, int n_ranks) {
  GRANET_ASSERT(rank >= 0 && rank < n_ranks, "home_grains: rank outside [0, n_ranks)");
  const std::vector<std::size_t> first = even_blocks(order.size(), n_ranks);
  std::vector<bool> home(order.size(), false);
  for (std::size_t k = first[static_cast<std::size_t>(rank)]; k < first[static_cast<std::size_t>(rank) + 1]; ++k)
    home[order[k]] = true;
  return home;
}

}  // namespace granet::network
