#pragma once
// The grains of a packing over the MPI ranks by position, decided before any contact is known:
// every rank computes it alike from the grains alone, so that each can find the contacts of
// its own grains (find_contacts with a home set) and none needs all of them. Trilinos-free.
#include <cstddef>
#include <vector>

#include "granet/core/packing.hpp"

namespace granet::network {

/// Every grain in a deterministic, spatially coherent order: binned over a coarse grid of the
/// fractional coordinates (about two mean diameters a bin), bins lexicographically, then by
/// index. ElasticDofs numbers the backbone grains in this order, so that contiguous blocks of
/// it, one per rank, are compact slabs.
std::vector<std::size_t> spatial_order(const Packing& packing);

/// The home grains of `rank`: block `rank` of even_blocks(n, n_ranks) over `order` (contiguous,
/// sizes differing by at most one). One flag per grain; the ranks' blocks cover every grain once.
std::vector<bool> home_grains(const std::vector<std::size_t>& order, int rank, int n_ranks);

}  // namespace granet::network
