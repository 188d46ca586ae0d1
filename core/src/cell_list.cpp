#include "granet/core/cell_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "granet/core/error.hpp"

namespace granet {
namespace {

/// Grains sorted into bins; `start[b] .. start[b + 1]` index `members` of bin b.
struct Bins {
  std::array<int, 3> dims{};
  std::vector<std::array<int, 3>> bin_of;
  std::vector<std::size_t> start;
  std::vector<std::size_t> members;

  std::size_t flat(int b0, int b1, int b2) const {
    return (static_cast<std::size_t>(b0) * dims[1] + b1) * dims[2] + b2;
  }
  int wrap(int v, int d) const { return ((v % dims[d]) + dims[d]) % dims[d]; }

  /// Distinct bins around (and including) bin b, sorted; fewer than 27 when the grid is only
  /// one or two bins wide and neighbours wrap onto each other.
  void neighbours(const std::array<int, 3>& b, std::vector<std::size_t>& out) const {
    out.clear();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) out.push_back(flat(wrap(b[0] + dx, 0), wrap(b[1] + dy, 1), wrap(b[2] + dz, 2)));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
};

Bins bin_grains(const Cell& cell, const std::vector<Eigen::Vector3d>& position, double reach) {
  Bins bins;
  const Eigen::Vector3d widths = cell.widths();
  for (int d = 0; d < 3; ++d) bins.dims[d] = std::max(1, static_cast<int>(std::floor(widths[d] / reach)));
  const std::size_t n = position.size(), n_bins = bins.flat(bins.dims[0] - 1, bins.dims[1] - 1, bins.dims[2] - 1) + 1;
  bins.bin_of.resize(n);
  std::vector<std::size_t> count(n_bins + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d s = cell.to_fractional(position[k]);
    for (int d = 0; d < 3; ++d) {
      const double frac = s[d] - std::floor(s[d]);
      bins.bin_of[k][d] = std::min(bins.dims[d] - 1, static_cast<int>(frac * bins.dims[d]));
    }
    ++count[bins.flat(bins.bin_of[k][0], bins.bin_of[k][1], bins.bin_of[k][2]) + 1];
  }
  for (std::size_t b = 0; b < n_bins; ++b) count[b + 1] += count[b];
  bins.start = count;
  bins.members.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t b = bins.flat(bins.bin_of[k][0], bins.bin_of[k][1], bins.bin_of[k][2]);
    bins.members[count[b]++] = k;
  }
  return bins;
}

}  // namespace

std::vector<NearPair> find_near_pairs(const Cell& cell, const std::vector<Eigen::Vector3d>& position,
                                      const std::vector<double>& radius, double margin, const char* what,
                                      const std::vector<bool>* home) {
  const std::size_t n = position.size();
  std::vector<NearPair> pairs;
  if (n == 0) return pairs;
  GRANET_ASSERT(home == nullptr || home->size() == n, "find_near_pairs: one home flag per grain");
  const double largest = *std::max_element(radius.begin(), radius.end());
  const double reach = 2.0 * largest + margin;
  const double smallest_width = cell.widths().minCoeff();
  GRANET_REQUIRE(smallest_width > 2.0 * reach,
                 std::string(what) + ": the cell's smallest width (" + std::to_string(smallest_width) +
                     " m) must exceed twice the largest diameter" + (margin > 0.0 ? " plus the skin" : "") + " (" +
                     std::to_string(2.0 * reach) + " m) for contacts to be unique under the minimum-image convention" +
                     // A file whose radius column holds diameters doubles every diameter.
                     (smallest_width > 2.0 * (largest + margin)
                          ? "; it would for diameters half as large: does the radius column hold diameters?"
                          : ""));
  const Bins bins = bin_grains(cell, position, reach);
  const auto is_home = [home](std::size_t k) { return home == nullptr || (*home)[k]; };
  std::size_t n_home = n;
  if (home != nullptr) n_home = static_cast<std::size_t>(std::count(home->begin(), home->end(), true));
  pairs.reserve(8 * n_home);
  std::vector<std::size_t> around;
  std::vector<NearPair> row;
  bool sorted = true;  // pairs found from a home grain j > i of a foreign grain i come out of order
  for (std::size_t k = 0; k < n; ++k) {
    if (!is_home(k)) continue;
    bins.neighbours(bins.bin_of[k], around);
    row.clear();
    for (std::size_t b : around) {
      for (std::size_t m = bins.start[b]; m < bins.start[b + 1]; ++m) {
        const std::size_t other = bins.members[m];
        // Each pair once: from its lower grain, or from its upper one when the lower is foreign.
        if (other == k || (other < k && is_home(other))) continue;
        const std::size_t i = std::min(k, other), j = std::max(k, other);
        NearPair pair;
        pair.branch = cell.min_image(position[j] - position[i], &pair.image);
        const double cutoff = radius[i] + radius[j] + margin;
        if (pair.branch.squaredNorm() >= cutoff * cutoff) continue;
        pair.i = i;
        pair.j = j;
        row.push_back(pair);
        if (i < k) sorted = false;
      }
    }
    std::sort(row.begin(), row.end(), [](const NearPair& a, const NearPair& b) { return a.j < b.j; });
    pairs.insert(pairs.end(), row.begin(), row.end());
  }
  if (!sorted)
    std::sort(pairs.begin(), pairs.end(),
              [](const NearPair& a, const NearPair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return pairs;
}

}  // namespace granet
