#pragma once
// Rattlers: grains that carry no force. Shared by the network (which reports them, of the whole
// network or of a rank's part) and the DEM (whose equilibrium criteria apply to the
// force-carrying grains only). One peel for all of them.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace granet {

/// How the peels of several parts of one contact graph (an MPI rank's each) agree, as callbacks
/// so that core names no communicator (network_part.cpp gives the collectives).
struct PeelExchange {
  /// The sum over the parts of each part's count of grains removed in a round.
  std::function<std::uint64_t(std::uint64_t)> sum;
  /// Every part's removal flags (one byte a grain, 1 for removed) merged by maximum, in place.
  std::function<void(std::vector<unsigned char>&)> merge;
};

/// Grains left without contacts when grains with fewer than two contacts are removed
/// repeatedly (docs/info.md says why): the complement of the contact graph's 2-core, which is
/// unique, whatever the order of removal. `edges` are the contacts as grain pairs; one flag per
/// grain.
///
/// Of a part: `home` flags the grains whose contacts are all in `edges` (empty: every grain),
/// and only they are peeled here; after each round the parts exchange their removals through
/// `exchange` (which must then be given, and is collective), until a round removes none
/// anywhere. Every part then returns the whole graph's flags.
std::vector<bool> find_rattlers(std::size_t n_grains, const std::vector<std::pair<std::size_t, std::size_t>>& edges,
                                const std::vector<bool>& home = {}, const PeelExchange* exchange = nullptr);

}  // namespace granet
