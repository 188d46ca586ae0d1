#pragma once
// Rattlers: grains that carry no force. Shared by the network (which reports them) and the
// DEM (whose equilibrium criteria apply to the force-carrying grains only).
#include <cstddef>
#include <utility>
#include <vector>

namespace granet {

/// Grains left without contacts when grains with fewer than two contacts are removed
/// repeatedly (docs/info.md says why). `edges` are the contacts as grain pairs; one flag per grain.
std::vector<bool> find_rattlers(std::size_t n_grains, const std::vector<std::pair<std::size_t, std::size_t>>& edges);

}  // namespace granet
