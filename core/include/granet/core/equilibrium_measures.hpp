#pragma once
// How far a packing is from static equilibrium: one definition (docs/equilibrium.md) for the
// DEM's stopping criteria (relax, prepare, compress) and for the report of `granet info`.
//
// Over the force-carrying grains (the non-rattlers of the contacts given), with the elastic
// contact forces only:
//   force imbalance   max_k |sum_c F_c on k| / <F_N>
//   torque imbalance  max_k |sum_c R_k n x F_c| / (<F_N> <D>)
//   kinetic ratio     kinetic energy per grain / elastic energy per contact
// where <F_N> is the mean normal force over the contacts and <D> the mean diameter of the
// force-carrying grains. The kinetic energy leaves out the spin of a grain about the line its
// contact normals all lie on: no contact resists that spin (no twisting resistance in the law).
#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace granet {

/// The elastic load of one contact between grains i and j.
struct ContactLoad {
  std::size_t i = 0;
  std::size_t j = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();            ///< n_ij, from i to j
  double normal_force = 0.0;                                   ///< elastic F_N [N]
  Eigen::Vector3d tangential_force = Eigen::Vector3d::Zero();  ///< elastic F_T, by i on j [N]
  double energy = 0.0;                                         ///< elastic energy [J]
};

/// The grains: radii (lever arms, as in the rigidity matrix), masses, moments of inertia and
/// velocities, one entry per grain. A view for the length of one call: it refers to the
/// caller's vectors and must not outlive them.
struct GrainMotion {
  const std::vector<double>& radius;
  const std::vector<double>& mass;
  const std::vector<double>& moment_of_inertia;
  const std::vector<Eigen::Vector3d>& velocity;
  const std::vector<Eigen::Vector3d>& spin;
};

struct EquilibriumMeasures {
  std::size_t contacts = 0;
  std::size_t force_carrying_grains = 0;
  double mean_normal_force = 0.0;  ///< <F_N> over the contacts [N]
  /// Infinite when there are no contacts or no force-carrying grains.
  double force_imbalance = 0.0;
  double torque_imbalance = 0.0;
  double kinetic_ratio = 0.0;
};

/// One MPI rank's share of the measures (granet::network's parts of a network): the contacts
/// given are every contact of its `home` grains, the `rattler` flags are the whole network's
/// for the grains given (all of them, or those the rank holds), and `sum` and `max` combine
/// values over the ranks, in place. Each contact counts on the rank of its lower grain; each
/// grain, its net force and its motion, on its home rank. The default share measures the
/// contacts given alone, their rattlers found from them.
struct EquilibriumShare {
  const std::vector<bool>* home = nullptr;
  const std::vector<bool>* rattler = nullptr;
  std::function<void(double*, int)> sum, max;
};

EquilibriumMeasures measure_equilibrium(const std::vector<ContactLoad>& contacts, const GrainMotion& grains,
                                        const EquilibriumShare& share = {});

}  // namespace granet
