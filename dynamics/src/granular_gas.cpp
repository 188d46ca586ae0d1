#include "granet/dynamics/granular_gas.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "granet/core/error.hpp"

namespace granet::dynamics {

double diameter_uniform_by_volume(double d1, double d2, double u) {
  return 1.0 / std::sqrt(1.0 / (d1 * d1) - u * (1.0 / (d1 * d1) - 1.0 / (d2 * d2)));
}

Packing granular_gas(const GasOptions& options, std::mt19937_64& rng) {
  GRANET_REQUIRE(options.n >= 2, "gas: at least two grains");
  GRANET_REQUIRE(options.smallest_diameter > 0.0 && options.size_ratio >= 1.0, "gas: diameters must be positive, ratio >= 1");
  GRANET_REQUIRE(options.solid_fraction > 0.0 && options.solid_fraction <= 0.36,
                 "gas: solid fraction must lie in (0, 0.36] (random sequential addition cannot go much further)");
  const double d1 = options.smallest_diameter, d2 = options.size_ratio * d1;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> diameters(options.n);
  double solid = 0.0;
  for (double& d : diameters) {
    d = diameter_uniform_by_volume(d1, d2, uniform(rng));
    solid += std::acos(-1.0) / 6.0 * d * d * d;
  }
  // Largest first: random sequential addition packs better that way.
  std::sort(diameters.begin(), diameters.end(), std::greater<double>());
  const double side = std::cbrt(solid / options.solid_fraction);
  Packing p;
  p.material = options.material;
  p.cell = Cell::orthogonal(side, side, side);
  // Hash grid of bin width d2: an overlap can only be with grains of the 27 neighbouring bins.
  const int bins = std::max(1, static_cast<int>(side / d2));
  const double width = side / bins;
  std::unordered_map<long long, std::vector<std::size_t>> grid;
  auto key = [&](int a, int b, int c) {
    auto w = [&](int v) { return ((v % bins) + bins) % bins; };
    return (static_cast<long long>(w(a)) * bins + w(b)) * bins + w(c);
  };
  const long long attempts_per_grain = 200000;
  for (std::size_t k = 0; k < options.n; ++k) {
    bool placed = false;
    for (long long attempt = 0; attempt < attempts_per_grain && !placed; ++attempt) {
      const Eigen::Vector3d x(uniform(rng) * side, uniform(rng) * side, uniform(rng) * side);
      const int b0 = static_cast<int>(x[0] / width), b1 = static_cast<int>(x[1] / width), b2 = static_cast<int>(x[2] / width);
      bool free = true;
      for (int da = -1; da <= 1 && free; ++da)
        for (int db = -1; db <= 1 && free; ++db)
          for (int dc = -1; dc <= 1 && free; ++dc) {
            const auto found = grid.find(key(b0 + da, b1 + db, b2 + dc));
            if (found == grid.end()) continue;
            for (std::size_t other : found->second) {
              const double reach = 0.5 * (diameters[k] + p.diameter[other]);
              if (p.cell.min_image(p.position[other] - x).squaredNorm() < reach * reach) {
                free = false;
                break;
              }
            }
          }
      if (!free) continue;
      p.add_grain(static_cast<std::int64_t>(k + 1), x, diameters[k]);
      grid[key(b0, b1, b2)].push_back(k);
      placed = true;
    }
    GRANET_REQUIRE(placed, "gas: could not place grain " + std::to_string(k + 1) + " at solid fraction " +
                               std::to_string(options.solid_fraction) + "; ask for a lower one");
  }
  return p;
}

}  // namespace granet::dynamics
