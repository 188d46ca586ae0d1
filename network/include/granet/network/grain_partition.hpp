#pragma once
// The grains of a packing over the MPI ranks by position, decided before any contact is known:
// every rank computes it alike from the grains alone, so that each can find the contacts of
// its own grains (find_contacts with a home set) and none needs all of them. Trilinos-free.
#include <array>
#include <cstddef>
#include <vector>

#include "granet/core/packing.hpp"

namespace granet::network {

/// The coarse grid of spatial_order over the fractional coordinates: `count[d]` bins along cell
/// vector d, each at least two of the largest diameters wide, so that grains in contact lie in
/// the same bin or in adjacent ones (periodically). Bins are numbered lexicographically, the
/// first coordinate slowest. Defined by the largest diameter because a maximum is the same
/// however the grains are split among readers (a sum, for a mean, is not to the last bit).
struct SpatialBins {
  SpatialBins(const Cell& cell, double largest_diameter);
  std::array<int, 3> count{1, 1, 1};
  long long size() const { return static_cast<long long>(count[0]) * count[1] * count[2]; }
  /// The bin of a position inside the cell.
  long long bin_of(const Cell& cell, const Eigen::Vector3d& position) const;
  /// The bins adjacent to `bin` and itself, each once, ascending (27 unless a count is below 3).
  std::vector<long long> neighbourhood(long long bin) const;
};

/// Every grain in a deterministic, spatially coherent order: by bin of SpatialBins, then by
/// index. ElasticDofs numbers the backbone grains in this order, so that contiguous blocks of
/// it, one per rank, are compact slabs.
std::vector<std::size_t> spatial_order(const Packing& packing);

/// The home grains of `rank`: block `rank` of even_blocks(n, n_ranks) over `order` (contiguous,
/// sizes differing by at most one). One flag per grain; the ranks' blocks cover every grain once.
std::vector<bool> home_grains(const std::vector<std::size_t>& order, int rank, int n_ranks);

}  // namespace granet::network
