#pragma once
// The linked-cell search of granet: grains binned over the fractional coordinates of the
// periodic cell, bins at least one reach wide, so that every pair closer than the reach joins
// grains of neighbouring bins. O(N). Serves the DEM's neighbour list and the network's contacts.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "granet/core/cell.hpp"

namespace granet {

/// Two grains i < j with r_ij = x_j + h image - x_i, the minimum-image separation.
struct NearPair {
  std::size_t i = 0;
  std::size_t j = 0;
  Eigen::Vector3i image = Eigen::Vector3i::Zero();
  Eigen::Vector3d branch = Eigen::Vector3d::Zero();  ///< r_ij [m]
};

/// Every pair i < j with |r_ij| < R_i + R_j + margin, sorted by (i, j). Throws InputError when
/// the smallest cell width is not above twice the reach (2 max R + margin): below that the
/// minimum image of a pair is not unique. `what` names the caller in that message.
///
/// With `home` (one flag per grain), only the pairs with at least one home grain, the same pairs
/// to the last bit as the whole search finds, in the same order: a rank's part of the search,
/// in time and memory proportional to its home grains (the bins still hold every grain).
std::vector<NearPair> find_near_pairs(const Cell& cell, const std::vector<Eigen::Vector3d>& position,
                                      const std::vector<double>& radius, double margin, const char* what,
                                      const std::vector<bool>* home = nullptr);

}  // namespace granet
