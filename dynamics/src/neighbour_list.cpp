// The engine's Verlet neighbour list: the pairs within reach (R_i + R_j + skin) from core's
// cell list, the tangential history carried over from the previous list, the per-pair
// constants of the force loop, and the test of when the list must be rebuilt.
#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/LU>

#include "granet/core/cell_list.hpp"
#include "granet/core/hertz_mindlin.hpp"
#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {
namespace {

/// The Frobenius norm of F - I: a bound on how much the affine part of the motion since the
/// last rebuild can have shortened a unit branch vector.
double affine_change(const Eigen::Matrix3d& deformation) {
  return (deformation - Eigen::Matrix3d::Identity()).norm();
}

}  // namespace

void Engine::rebuild_neighbours(bool wrap) {
  const std::size_t n = position_.size();
  const Cell cell(h_, origin_);
  // Wrap grains into the cell; pair images follow (image' = image + w_i - w_j).
  std::vector<Eigen::Vector3i> shift(n, Eigen::Vector3i::Zero());
  if (wrap) {
    for (std::size_t k = 0; k < n; ++k)
      if (!cell.contains(position_[k])) position_[k] = cell.wrap(position_[k], &shift[k]);
  }
  std::vector<Pair> fresh;
  {
    const std::vector<NearPair> near = find_near_pairs(cell, position_, radius_, skin_, "engine");
    fresh.reserve(near.size());
    for (const NearPair& p : near)
      fresh.push_back({static_cast<std::uint32_t>(p.i), static_cast<std::uint32_t>(p.j), p.image});
  }
  // Carry the tangential history over: both lists are sorted by (i, j), and a pair is within
  // reach under one image only (the cell is wider than twice the reach).
  std::vector<Eigen::Vector3d> fresh_force(fresh.size(), Eigen::Vector3d::Zero());
  std::vector<double> fresh_stiffness(fresh.size(), 0.0);
  std::size_t old = 0;
  for (std::size_t p = 0; p < fresh.size() && old < pairs_.size(); ++p) {
    const auto key = std::make_pair(fresh[p].i, fresh[p].j);
    while (old < pairs_.size() && std::make_pair(pairs_[old].i, pairs_[old].j) < key) ++old;
    if (old < pairs_.size() && std::make_pair(pairs_[old].i, pairs_[old].j) == key) {
      const Eigen::Vector3i image = pairs_[old].image + shift[pairs_[old].i] - shift[pairs_[old].j];
      if (image == fresh[p].image) {
        fresh_force[p] = pair_force_[old];
        fresh_stiffness[p] = pair_stiffness_[old];
      }
    }
  }
  pairs_ = std::move(fresh);
  pair_force_ = std::move(fresh_force);
  pair_stiffness_ = std::move(fresh_stiffness);
  pair_normal_force_.assign(pairs_.size(), 0.0);
  // Constants of each pair, so that the force loop neither divides nor looks them up.
  pair_diameter_.resize(pairs_.size());
  pair_reduced_mass_.resize(pairs_.size());
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t i = pairs_[p].i, j = pairs_[p].j;
    pair_diameter_[p] = HertzMindlinLaw::contact_diameter(2.0 * radius_[i], 2.0 * radius_[j]);
    pair_reduced_mass_[p] = 1.0 / (inverse_mass_[i] + inverse_mass_[j]);
  }
  reference_position_ = position_;
  reference_h_inverse_ = h_.inverse();
  ++rebuilds_;
}

bool Engine::neighbours_stale() const {
  // A pair outside the list was farther apart than R_i + R_j + skin at the rebuild; it can only
  // touch once the grains' own displacements and the affine shortening together exceed the skin.
  const Eigen::Matrix3d deformation = h_ * reference_h_inverse_;
  double largest2 = 0.0;
  for (std::size_t k = 0; k < position_.size(); ++k) {
    const Eigen::Vector3d affine = origin_ + deformation * (reference_position_[k] - origin_);
    largest2 = std::max(largest2, (position_[k] - affine).squaredNorm());
  }
  return 2.0 * std::sqrt(largest2) + affine_change(deformation) * (2.0 * largest_radius_ + skin_) >= skin_;
}

}  // namespace granet::dynamics
