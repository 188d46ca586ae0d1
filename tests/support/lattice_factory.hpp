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

#include <random>

namespace granet::testing {

/// Diamond crystal of n^3 cubic cells (8 n^3 grains): each grain has 4 neighbours at distance
/// diameter * (1 - relative_overlap). A non-Bravais lattice: its grains are not inversion
/// centres, so shear relaxes non-affinely.
inline Packing diamond(int n, double diameter, double relative_overlap) {
  Packing p;
  const double bond = diameter * (1.0 - relative_overlap);
  const double a = 4.0 * bond / std::sqrt(3.0);
  p.cell = Cell::orthogonal(n * a, n * a, n * a);
  const Eigen::Vector3d fcc[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::int64_t id = 1;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        for (const auto& b : fcc)
          for (double shift : {0.0, 0.25}) {
            const Eigen::Vector3d s = Eigen::Vector3d(x, y, z) + b + Eigen::Vector3d::Constant(shift + 0.1);
            p.add_grain(id++, s * a, diameter);
          }
  return p;
}

/// An FCC crystal with random diameters (1 +- spread) and displaced centres (+- jitter, both
/// relative to `diameter`): a disordered network with random overlaps, some contacts lost.
inline Packing perturbed_fcc(int n, double diameter, double relative_overlap, double spread, double jitter,
                             unsigned seed) {
  Packing p = face_centred_cubic(n, diameter, relative_overlap);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < p.n_grains(); ++k) {
    p.diameter[k] = diameter * (1.0 + spread * u(rng));
    p.position[k] += diameter * jitter * Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  p.wrap_into_cell();
  return p;
}

}  // namespace granet::testing

namespace granet::testing {

/// Simple cubic crystal with spacing diameter (1 - relative_overlap) along axis 1 and
/// diameter (1 - relative_overlap / 2) across, in which grain `floppy` is made smaller,
/// diameter (1 - relative_overlap), so that it touches only its two neighbours along axis 1:
/// a two-coordinated grain, with one floppy mode (rotation about axis 1).
inline Packing simple_cubic_with_two_coordinated_grain(int n, double diameter, double relative_overlap,
                                                       std::size_t floppy) {
  Packing p;
  const double ax = diameter * (1.0 - relative_overlap), ay = diameter * (1.0 - 0.5 * relative_overlap);
  p.cell = Cell::orthogonal(n * ax, n * ay, n * ay);
  std::int64_t id = 1;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) p.add_grain(id++, Eigen::Vector3d((x + 0.5) * ax, (y + 0.5) * ay, (z + 0.5) * ay), diameter);
  p.diameter[floppy] = diameter * (1.0 - relative_overlap);
  return p;
}

}  // namespace granet::testing
