#include "granet/network/grain_partition.hpp"

#include <algorithm>
#include <numeric>

#include "granet/core/error.hpp"
#include "granet/network/dof_layout.hpp"

namespace granet::network {

SpatialBins::SpatialBins(const Cell& cell, double largest_diameter) {
  const Eigen::Vector3d widths = cell.widths();
  for (int d = 0; d < 3; ++d) count[d] = std::max(1, static_cast<int>(widths[d] / (2.0 * largest_diameter)));
}

long long SpatialBins::bin_of(const Cell& cell, const Eigen::Vector3d& position) const {
  const Eigen::Vector3d s = cell.to_fractional(position);
  long long bin = 0;
  for (int d = 0; d < 3; ++d) bin = bin * count[d] + std::min(count[d] - 1, std::max(0, static_cast<int>(s[d] * count[d])));
  return bin;
}

std::vector<long long> SpatialBins::neighbourhood(long long bin) const {
  const long long c[3] = {bin / (static_cast<long long>(count[1]) * count[2]), (bin / count[2]) % count[1], bin % count[2]};
  // Along each vector the bins c - 1, c, c + 1, periodically; fewer when the count is below 3.
  long long along[3][3];
  int n_along[3];
  for (int d = 0; d < 3; ++d) {
    n_along[d] = std::min(count[d], 3);
    for (int k = 0; k < n_along[d]; ++k) along[d][k] = (c[d] + (k - 1) + count[d]) % count[d];
  }
  std::vector<long long> bins;
  bins.reserve(27);
  for (int a = 0; a < n_along[0]; ++a)
    for (int b = 0; b < n_along[1]; ++b)
      for (int e = 0; e < n_along[2]; ++e)
        bins.push_back((along[0][a] * count[1] + along[1][b]) * count[2] + along[2][e]);
  std::sort(bins.begin(), bins.end());
  return bins;
}

std::vector<std::size_t> spatial_order(const Packing& packing) {
  const std::size_t n = packing.n_grains();
  const double largest = n ? *std::max_element(packing.diameter.begin(), packing.diameter.end()) : 1.0;
  const SpatialBins bins(packing.cell, largest);
  std::vector<long long> bin(n);
  for (std::size_t k = 0; k < n; ++k) bin[k] = bins.bin_of(packing.cell, packing.position[k]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return bin[a] != bin[b] ? bin[a] < bin[b] : a < b; });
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
