#pragma once
// The contact network of a packing: geometric contacts under the minimum-image convention,
// their Hertz forces (plus stored tangential forces), and the force-carrying backbone.
#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "granet/core/packing.hpp"

namespace granet::network {

/// Two grains i < j whose spheres overlap: h = (D_i + D_j)/2 - |r_ij| > 0.
struct Contact {
  std::size_t i = 0;
  std::size_t j = 0;
  Eigen::Vector3i image = Eigen::Vector3i::Zero();  ///< r_ij = x_j + h image - x_i
  Eigen::Vector3d branch = Eigen::Vector3d::Zero();  ///< r_ij, from i to the nearest image of j [m]
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< n_ij = r_ij / |r_ij|
  double overlap = 0.0;                              ///< h [m]
  double contact_diameter = 0.0;                     ///< d_ij = 2 D_i D_j / (D_i + D_j) [m]
};

/// All overlapping pairs, sorted by (i, j). Linked-cell search, O(N).
/// Throws InputError if a cell width is below twice the largest diameter, where the minimum
/// image would not be unique.
/// With `home` (one flag per grain, e.g. a rank's home_grains): only the contacts that touch a
/// home grain, exactly as the whole search gives them.
std::vector<Contact> find_contacts(const Packing& packing, const std::vector<bool>* home = nullptr);

/// Grains that carry no force: those left without contacts when grains with fewer than two
/// contacts are removed repeatedly (docs/info.md says why). Returns one flag per grain.
std::vector<bool> find_rattlers(std::size_t n_grains, const std::vector<Contact>& contacts);

/// Which part of the network a rank holds (network_part.hpp); the whole network by default.
///
/// A part's grains are those of the packing it goes with: every grain of the whole packing
/// (read whole), or only those the rank holds (grain_part.hpp: its home grains and their halo,
/// `n_whole_grains` of the whole packing), in either case indexed as that packing indexes them.
struct NetworkPart {
  int rank = 0, n_ranks = 1;
  /// The grains this part is for (grain_partition.hpp's home_grains), one flag per grain of
  /// its packing; empty for the whole network (every grain home).
  std::vector<bool> home;
  /// Grains of the whole packing when the part's packing holds only some; 0: all of them.
  std::size_t n_whole_grains = 0;
  /// The backbone's node numbering over the ranks, decided when the part was built: each held
  /// grain's node (-1 for a rattler), and rank r's nodes [first_node_of_rank[r],
  /// first_node_of_rank[r + 1]), those of its home backbone grains in the spatial order.
  std::vector<long long> node_of_grain;
  std::vector<std::size_t> first_node_of_rank;
  /// Sum, or maximum, of values over the ranks whose parts make the network, in place
  /// (collectives over their communicator, which the data model does not name).
  std::function<void(double*, int)> sum, max;
};

/// The network with its forces. Forces are those exerted by i on j:
/// F_ij = normal_force n_ij + tangential_force.
///
/// A part of the network (built by build_network_part) holds the contacts that touch its home
/// grains: each home grain's contacts are all there, and a contact between two ranks' grains
/// is on both. Its per-grain fields are of its packing's grains (NetworkPart), its counts are
/// of the whole network (the same on every rank).
struct ContactNetwork {
  std::vector<Contact> contacts;                  ///< every geometric contact (of the part)
  std::vector<double> normal_force;               ///< Hertz F_N of each contact [N]
  std::vector<Eigen::Vector3d> tangential_force;  ///< stored F_T, zero if none [N]
  std::vector<bool> is_rattler;                   ///< per grain
  std::vector<std::size_t> backbone;              ///< indices of contacts between non-rattlers
  std::size_t n_rattlers = 0;
  /// Stored contacts (from the file) that no longer overlap; their forces are ignored.
  std::size_t n_stale_stored_contacts = 0;
  NetworkPart part;

  /// A part on several ranks may hold no grain (more ranks than grains): its home is empty.
  bool is_part() const { return part.n_ranks > 1 || !part.home.empty(); }
  /// Grains of the whole packing, of which `packing` (the network's) holds all or a part's.
  std::size_t n_whole_grains(const Packing& packing) const {
    return part.n_whole_grains ? part.n_whole_grains : packing.n_grains();
  }
  /// Whether this rank holds every contact: the whole network, or a part on one rank.
  bool holds_every_contact() const { return !is_part() || part.n_ranks == 1; }
  bool is_home(std::size_t grain) const { return part.home.empty() || part.home[grain]; }
  /// Whether this rank counts contact c in sums over contacts: the rank of its lower grain
  /// does, so that over the ranks each contact counts once.
  bool counts(std::size_t c) const { return is_home(contacts[c].i); }

  Eigen::Vector3d force(std::size_t c) const {
    return normal_force[c] * contacts[c].normal + tangential_force[c];
  }
};

ContactNetwork build_contact_network(const Packing& packing);

/// `values` summed (or their maxima taken) over the ranks whose parts make `network`, in place;
/// unchanged for the whole network. Collective over the parts' ranks.
void sum_over_parts(const ContactNetwork& network, double* values, int count);
void max_over_parts(const ContactNetwork& network, double* values, int count);

}  // namespace granet::network
