#include "granet/core/rattlers.hpp"

#include "granet/core/error.hpp"

namespace granet {

std::vector<bool> find_rattlers(std::size_t n_grains, const std::vector<std::pair<std::size_t, std::size_t>>& edges,
                                const std::vector<bool>& home, const PeelExchange* exchange) {
  GRANET_ASSERT(home.empty() || home.size() == n_grains, "find_rattlers: one home flag per grain");
  GRANET_ASSERT(home.empty() || exchange, "find_rattlers: a part's peel needs the exchange with the others");
  const auto is_home = [&](std::size_t k) { return home.empty() || home[k]; };
  // Incidence of every grain the edges name (CSR over the edges).
  std::vector<std::size_t> start(n_grains + 1, 0);
  for (const auto& [i, j] : edges) {
    ++start[i + 1];
    ++start[j + 1];
  }
  for (std::size_t k = 0; k < n_grains; ++k) start[k + 1] += start[k];
  std::vector<std::size_t> incident(start[n_grains]), fill(start.begin(), start.end() - 1);
  for (std::size_t c = 0; c < edges.size(); ++c) {
    incident[fill[edges[c].first]++] = c;
    incident[fill[edges[c].second]++] = c;
  }
  // A home grain's degree is complete here: every contact it has is in `edges`.
  std::vector<std::size_t> degree(n_grains, 0), queue;
  for (std::size_t k = 0; k < n_grains; ++k) {
    if (!is_home(k)) continue;
    degree[k] = start[k + 1] - start[k];
    if (degree[k] < 2) queue.push_back(k);
  }
  std::vector<unsigned char> removed(n_grains, 0);
  std::vector<bool> edge_removed(edges.size(), false);
  // Grain k is gone, and its contacts with it; home neighbours left with fewer than two are next.
  const auto drop = [&](std::size_t k) {
    for (std::size_t e = start[k]; e < start[k + 1]; ++e) {
      const std::size_t c = incident[e];
      if (edge_removed[c]) continue;
      edge_removed[c] = true;
      const std::size_t other = edges[c].first == k ? edges[c].second : edges[c].first;
      if (is_home(other) && --degree[other] < 2 && !removed[other]) queue.push_back(other);
    }
  };
  while (true) {
    std::uint64_t removed_here = 0;
    while (!queue.empty()) {
      const std::size_t k = queue.back();
      queue.pop_back();
      if (removed[k]) continue;
      removed[k] = 1;
      ++removed_here;
      drop(k);
    }
    // A round in which no part removed a grain brings no news: the peel is done.
    if (!exchange || exchange->sum(removed_here) == 0) break;
    std::vector<unsigned char> everywhere = removed;
    exchange->merge(everywhere);
    for (std::size_t k = 0; k < n_grains; ++k) {
      if (everywhere[k] && !removed[k]) {
        removed[k] = 1;
        drop(k);
      }
    }
  }
  return std::vector<bool>(removed.begin(), removed.end());
}

}  // namespace granet
