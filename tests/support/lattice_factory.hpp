#pragma once
// Hand-built packings with exact answers, for the tests.
#include <cmath>
#include <string>

#include "granet/core/packing.hpp"

namespace granet::testing {

/// Simple cubic crystal of n^3 grains of diameter `diameter`, lattice constant
/// a = diameter * (1 - relative_overlap): every grain touches 6 neighbours with h = D - a.
inline Packing simple_cubic(int n, double diameter, double relative_overlap) {
  Packing p;
  const double a = diameter * (1.0 - relative_overlap);
  p.cell = Cell::orthogonal(n * a, n * a, n * a);
  std::int64_t id = 1;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) p.add_grain(id++, Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5) * a, diameter);
  return p;
}

/// FCC crystal of n^3 cubic cells (4 n^3 grains); nearest-neighbour distance
/// diameter * (1 - relative_overlap), cubic lattice constant sqrt(2) times that.
inline Packing face_centred_cubic(int n, double diameter, double relative_overlap) {
  Packing p;
  const double a = std::sqrt(2.0) * diameter * (1.0 - relative_overlap);
  p.cell = Cell::orthogonal(n * a, n * a, n * a);
  const Eigen::Vector3d basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::int64_t id = 1;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        for (const auto& b : basis) p.add_grain(id++, (Eigen::Vector3d(x, y, z) + b + Eigen::Vector3d::Constant(0.25)) * a, diameter);
  return p;
}

/// A periodic chain of n grains along axis 1 with spacing diameter * (1 - relative_overlap),
/// in a cell wide enough across that no other contacts form.
inline Packing chain(int n, double diameter, double relative_overlap) {
  Packing p;
  const double spacing = diameter * (1.0 - relative_overlap);
  p.cell = Cell::orthogonal(n * spacing, 5.0 * diameter, 5.0 * diameter);
  for (int k = 0; k < n; ++k) p.add_grain(k + 1, Eigen::Vector3d((k + 0.5) * spacing, 2.5 * diameter, 2.5 * diameter), diameter);
  return p;
}

/// Two grains touching along the unit vector `direction`, centre distance
/// diameter * (1 - relative_overlap), in a large cubic cell.
inline Packing pair(double diameter, double relative_overlap, const Eigen::Vector3d& direction) {
  Packing p;
  p.cell = Cell::orthogonal(10.0 * diameter, 10.0 * diameter, 10.0 * diameter);
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(5.0 * diameter);
  const Eigen::Vector3d half = 0.5 * diameter * (1.0 - relative_overlap) * direction.normalized();
  p.add_grain(1, centre - half, diameter);
  p.add_grain(2, centre + half, diameter);
  return p;
}

/// A path for a scratch file in the test's working directory, unique per MPI rank.
std::string scratch_path(const std::string& name);

}  // namespace granet::testing
