#include "granet/core/rattlers.hpp"

namespace granet {

std::vector<bool> find_rattlers(std::size_t n_grains, const std::vector<std::pair<std::size_t, std::size_t>>& edges) {
  std::vector<std::vector<std::size_t>> incident(n_grains);
  std::vector<std::size_t> degree(n_grains, 0);
  for (std::size_t c = 0; c < edges.size(); ++c) {
    incident[edges[c].first].push_back(c);
    incident[edges[c].second].push_back(c);
    ++degree[edges[c].first];
    ++degree[edges[c].second];
  }
  std::vector<bool> removed(n_grains, false), edge_removed(edges.size(), false);
  std::vector<std::size_t> queue;
  for (std::size_t k = 0; k < n_grains; ++k)
    if (degree[k] < 2) queue.push_back(k);
  while (!queue.empty()) {
    const std::size_t k = queue.back();
    queue.pop_back();
    if (removed[k]) continue;
    removed[k] = true;
    for (std::size_t c : incident[k]) {
      if (edge_removed[c]) continue;
      edge_removed[c] = true;
      const std::size_t other = edges[c].first == k ? edges[c].second : edges[c].first;
      --degree[k];
      if (--degree[other] < 2 && !removed[other]) queue.push_back(other);
    }
  }
  return removed;
}

}  // namespace granet
