#pragma once
// The benchmark's 4000-grain disordered network, until the DEM produces equilibrated packings:
// FCC sites (10^3 cubic cells) with diameters uniform by volume in [D1, 1.2 D1] (number density
// proportional to D^-3, as in the seed), the nearest-neighbour distance set to <D> and centres
// displaced at random, so that about half of the twelve neighbours of a site touch.
#include <cmath>
#include <random>

#include "granet/core/packing.hpp"

namespace granet::bench {

inline Packing disordered_packing(int cells, double jitter, unsigned seed) {
  const double d1 = 1e-3, d2 = 1.2e-3;
  const double mean = 2 * d1 * d2 / (d1 + d2);
  const double a = std::sqrt(2.0) * mean;
  Packing p;
  p.cell = Cell::orthogonal(cells * a, cells * a, cells * a);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0), v(-1.0, 1.0);
  const Eigen::Vector3d basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::int64_t id = 1;
  for (int x = 0; x < cells; ++x)
    for (int y = 0; y < cells; ++y)
      for (int z = 0; z < cells; ++z)
        for (const auto& b : basis) {
          // Inverse CDF of p(D) ~ D^-3 on [d1, d2].
          const double diameter = 1.0 / std::sqrt(1.0 / (d1 * d1) - u(rng) * (1.0 / (d1 * d1) - 1.0 / (d2 * d2)));
          const Eigen::Vector3d jiggle = jitter * mean * Eigen::Vector3d(v(rng), v(rng), v(rng));
          p.add_grain(id++, (Eigen::Vector3d(x, y, z) + b + Eigen::Vector3d::Constant(0.25)) * a + jiggle, diameter);
        }
  p.wrap_into_cell();
  return p;
}

}  // namespace granet::bench
