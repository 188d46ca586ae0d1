#include "granet/network/contact_network.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "granet/core/error.hpp"
#include "granet/core/hertz_mindlin.hpp"
#include "granet/core/rattlers.hpp"

namespace granet::network {
namespace {

/// Grains binned on a grid over the fractional coordinates, each bin at least as wide as the
/// largest contact distance, so that every contact joins grains of neighbouring bins.
class BinGrid {
public:
  BinGrid(const Packing& packing, double reach) {
    const Eigen::Vector3d widths = packing.cell.widths();
    for (int d = 0; d < 3; ++d) dims_[d] = std::max(1, static_cast<int>(std::floor(widths[d] / reach)));
    heads_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2], kNone);
    next_.assign(packing.n_grains(), kNone);
    bin_of_.resize(packing.n_grains());
    for (std::size_t k = 0; k < packing.n_grains(); ++k) {
      const Eigen::Vector3d s = packing.cell.to_fractional(packing.position[k]);
      std::array<int, 3> b;
      for (int d = 0; d < 3; ++d) {
        const double frac = s[d] - std::floor(s[d]);
        b[d] = std::min(dims_[d] - 1, static_cast<int>(frac * dims_[d]));
      }
      bin_of_[k] = b;
      const std::size_t flat = index(b);
      next_[k] = heads_[flat];
      heads_[flat] = k;
    }
  }

  /// Distinct bins around (and including) grain k's bin; fewer than 27 when the grid is
  /// only one or two bins wide and neighbours wrap onto each other.
  std::vector<std::size_t> neighbour_bins(std::size_t k) const {
    std::vector<std::size_t> bins;
    bins.reserve(27);
    const auto& b = bin_of_[k];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::array<int, 3> n{wrap(b[0] + dx, 0), wrap(b[1] + dy, 1), wrap(b[2] + dz, 2)};
          bins.push_back(index(n));
        }
    std::sort(bins.begin(), bins.end());
    bins.erase(std::unique(bins.begin(), bins.end()), bins.end());
    return bins;
  }

  template <class Visit>
  void for_each_in_bin(std::size_t bin, Visit&& visit) const {
    for (std::size_t k = heads_[bin]; k != kNone; k = next_[k]) visit(k);
  }

private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  int wrap(int v, int d) const { return ((v % dims_[d]) + dims_[d]) % dims_[d]; }
  std::size_t index(const std::array<int, 3>& b) const {
    return (static_cast<std::size_t>(b[0]) * dims_[1] + b[1]) * dims_[2] + b[2];
  }
  std::array<int, 3> dims_{};
  std::vector<std::size_t> heads_, next_;
  std::vector<std::array<int, 3>> bin_of_;
};

using ContactKey = std::tuple<std::size_t, std::size_t, int, int, int>;

ContactKey key_of(std::size_t i, std::size_t j, const Eigen::Vector3i& image) {
  return {i, j, image[0], image[1], image[2]};
}

}  // namespace

std::vector<Contact> find_contacts(const Packing& packing) {
  const std::size_t n = packing.n_grains();
  if (n == 0) return {};
  const double largest = *std::max_element(packing.diameter.begin(), packing.diameter.end());
  const Eigen::Vector3d widths = packing.cell.widths();
  GRANET_REQUIRE(widths.minCoeff() > 2.0 * largest,
                 "cell: its smallest width (" + std::to_string(widths.minCoeff()) +
                     " m) must exceed twice the largest diameter (" + std::to_string(largest) +
                     " m) for contacts to be unique under the minimum-image convention");
  const BinGrid grid(packing, largest);
  std::vector<Contact> contacts;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t bin : grid.neighbour_bins(i)) {
      grid.for_each_in_bin(bin, [&](std::size_t j) {
        if (j <= i) return;
        Contact c;
        c.branch = packing.cell.min_image(packing.position[j] - packing.position[i], &c.image);
        const double distance = c.branch.norm();
        const double overlap = 0.5 * (packing.diameter[i] + packing.diameter[j]) - distance;
        if (overlap <= 0.0) return;
        c.i = i;
        c.j = j;
        c.overlap = overlap;
        c.normal = c.branch / distance;
        c.contact_diameter = HertzMindlinLaw::contact_diameter(packing.diameter[i], packing.diameter[j]);
        contacts.push_back(c);
      });
    }
  }
  std::sort(contacts.begin(), contacts.end(),
            [](const Contact& a, const Contact& b) { return std::tie(a.i, a.j) < std::tie(b.i, b.j); });
  return contacts;
}

std::vector<bool> find_rattlers(std::size_t n_grains, const std::vector<Contact>& contacts) {
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  edges.reserve(contacts.size());
  for (const Contact& c : contacts) edges.emplace_back(c.i, c.j);
  return granet::find_rattlers(n_grains, edges);
}

ContactNetwork build_contact_network(const Packing& packing) {
  ContactNetwork network;
  network.contacts = find_contacts(packing);
  const std::size_t nc = network.contacts.size();
  const HertzMindlinLaw law(packing.material);
  network.normal_force.resize(nc);
  network.tangential_force.assign(nc, Eigen::Vector3d::Zero());
  std::map<ContactKey, std::size_t> index;
  for (std::size_t c = 0; c < nc; ++c) {
    const Contact& contact = network.contacts[c];
    network.normal_force[c] = law.normal_force(contact.contact_diameter, contact.overlap);
    index.emplace(key_of(contact.i, contact.j, contact.image), c);
  }
  for (const StoredContact& stored : packing.contacts) {
    // A contact stored as (j, i) has the opposite image and the opposite force.
    const bool flipped = stored.i > stored.j;
    const auto key = flipped ? key_of(stored.j, stored.i, -stored.image) : key_of(stored.i, stored.j, stored.image);
    const auto found = index.find(key);
    if (found == index.end()) {
      ++network.n_stale_stored_contacts;
      continue;
    }
    network.tangential_force[found->second] = flipped ? Eigen::Vector3d(-stored.tangential_force) : stored.tangential_force;
  }
  network.is_rattler = find_rattlers(packing.n_grains(), network.contacts);
  network.n_rattlers = static_cast<std::size_t>(std::count(network.is_rattler.begin(), network.is_rattler.end(), true));
  for (std::size_t c = 0; c < nc; ++c) {
    if (!network.is_rattler[network.contacts[c].i] && !network.is_rattler[network.contacts[c].j]) {
      network.backbone.push_back(c);
    }
  }
  return network;
}

}  // namespace granet::network
