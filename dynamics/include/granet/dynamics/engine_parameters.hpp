#pragma once
// Numerical and dissipation parameters of the DEM engine, and the equilibrium criteria.
// Every default is documented in docs/dynamics.md.
#include <cstddef>
#include <limits>

namespace granet::dynamics {

struct EngineParameters {
  /// Viscous normal damping, as a fraction of the critical damping 2 sqrt(m* K_N).
  double normal_damping = 0.98;
  /// Viscous tangential damping, fraction of 2 sqrt(m* K_T) (not stored in the spring).
  double tangential_damping = 0.0;
  /// Scale the tangential spring force by K_T,new / K_T,old when a contact unloads (the seed's
  /// law, tangential_law.hpp); false keeps it (a variant, for sensitivity studies).
  bool tangential_unloading_rescale = true;
  /// Cundall's local non-viscous damping: each force and torque component is reduced by
  /// this fraction of its magnitude when it accelerates the grain. 0 = off. (Stored as
  /// run/local_damping; files written before the rename have run/global_damping.)
  double local_damping = 0.0;
  /// Time step = fraction * min over contacts of sqrt(m* / K_N) (the period is 2 pi times that,
  /// 31 steps at 0.2). 0.2 since 24 December 2026 (0.1 before): the same states, in their
  /// classes, in 2-4 times fewer steps (docs/dynamics.md, "Integration").
  double time_step_fraction = 0.2;
  /// Verlet skin, as a fraction of the smallest diameter.
  double skin_fraction = 0.1;
  /// Cell inertia W = factor * total grain mass: the cell length l_a moves like a piston of
  /// mass W pushed by the face area times (internal - imposed) stress.
  double cell_mass_factor = 1.0;
  /// Damping of the cell motion, as a fraction of critical for the current cell stiffness.
  /// That stiffness is the affine one (the normal springs', cell_controller.cpp); a packing
  /// relaxes non-affinely and is softer, so 1 would overdamp the cell: 0.3 reaches the target
  /// stresses in 2-3 times fewer steps (docs/dynamics.md). Files written before have 1.
  double cell_damping = 0.3;
  /// Cap on |strain rate| of stress-controlled directions [1/s]; infinity = none.
  double max_strain_rate = std::numeric_limits<double>::infinity();
  /// Stress scale [Pa] that sets the time step while there are no contacts (a gas): the
  /// stiffness of a contact under that stress. 0 = use the imposed stress (or 10 kPa).
  double reference_stress = 0.0;
  /// Threads of the force loop: its pairs are cut into this many fixed slices, each summed
  /// into its own accumulators, which are added in slice order, so a run is bitwise
  /// reproducible for a given count (and differs in round-off between counts). 0 = automatic:
  /// one thread. Until 24 December 2026 automatic meant 2 from 4000 grains on; measured then
  /// on two free cores at 4000 grains, a second thread gained only where contacts are many and
  /// the cell fixed or minimised (1.4x on a static dense packing, 1.13x on DHi by FIRE) and lost
  /// elsewhere (0.95x on a frictional oedometric relaxation, 0.6x in a compressed gas): the
  /// grains' data crosses between the cores every step (docs/benchmarks.md).
  unsigned threads = 0;
  /// The grain count from which `threads = 0` meant 2 threads, until 24 December 2026: the
  /// count a checkpoint that recorded 0 was run with (states now record the count itself).
  static constexpr std::size_t kFormerAutoThreadsFrom = 4000;
  /// The thread count for n grains.
  unsigned resolved_threads(std::size_t /*n_grains*/) const { return threads > 0 ? threads : 1u; }
  void validate() const;
};

/// Thresholds of static equilibrium, on the force-carrying grains (not rattlers).
struct EquilibriumCriteria {
  double force = 1e-4;    ///< max |net force| / <F_N>
  double torque = 1e-4;   ///< max |net torque| / (<F_N> <D>)
  double stress = 1e-4;   ///< max |sigma_aa - imposed| / imposed, on stress-controlled directions
  double kinetic = 1e-5;  ///< kinetic energy per grain / mean elastic energy per contact
};

/// How far a state is from equilibrium, and which criteria it meets.
struct EquilibriumReport {
  double force_imbalance = 0.0;
  double torque_imbalance = 0.0;
  double stress_error = 0.0;
  double kinetic_ratio = 0.0;
  bool force_met = false, torque_met = false, stress_met = false, kinetic_met = false;
  std::size_t force_carrying_grains = 0;
  std::size_t contacts = 0;
  double mean_normal_force = 0.0;
  bool met() const { return force_met && torque_met && stress_met && kinetic_met; }
};

}  // namespace granet::dynamics
