#pragma once
// The starting point of the preparation protocols: a random, non-overlapping "granular gas"
// of polydisperse spheres in a cubic periodic cell.
#include <cstdint>
#include <random>

#include "granet/core/packing.hpp"

namespace granet::dynamics {

struct GasOptions {
  std::size_t n = 1000;
  double smallest_diameter = 1e-3;  ///< D1 [m]
  double size_ratio = 1.2;          ///< diameters in [D1, ratio D1]
  double solid_fraction = 0.35;     ///< of the gas (random sequential addition jams near 0.38)
  Material material;
};

/// Diameters uniform by volume between D1 and ratio D1 (number density proportional to D^-3,
/// as in the seed), centres placed one by one at random where they overlap no earlier grain.
/// Deterministic for a given generator state; throws InputError if the fraction cannot be
/// reached. Grains are at rest.
Packing granular_gas(const GasOptions& options, std::mt19937_64& rng);

/// D drawn from p(D) proportional to D^-3 on [d1, d2] (inverse of its cumulative distribution).
double diameter_uniform_by_volume(double d1, double d2, double u);

}  // namespace granet::dynamics
