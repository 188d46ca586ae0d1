#pragma once
// FIRE 2.0 (Bitzek et al., PRL 97, 170201, 2006; Guenole et al., Comput. Mater. Sci. 175,
// 109584, 2020): the engine's dynamics turned into a minimiser of the enthalpy over the grain
// positions and the stress-controlled cell strains. Each step the power P = F.v (grains) +
// Omega (sigma - sigma*) : L (cell) decides: downhill, the step grows and the velocity is bent
// towards the force; uphill, the grains go back half a step and everything stops. The engine
// applies it (fire.cpp); docs/dynamics.md, "Minimisation".
#include <cstdint>

namespace granet::dynamics {

/// Guenole et al.'s Table 1 values (dt_max and dt_min in units of FIRE's own dt_MD, below), and
/// the cell's step.
struct FireParameters {
  /// FIRE's dt_MD, the unit of its steps: this fraction of min sqrt(m*/K_N), whatever
  /// --dt-fraction (which sets the dynamics' step). FIRE's path is fictitious and its step
  /// adapts; tying it to the dynamics' step made the default's change from 0.1 to 0.2 (24
  /// December 2026) a change of FIRE's first, smallest and (but for the bound then in force)
  /// longest steps, for 31 % more steps on the six 4000-grain frictionless stages of seeds 1-3
  /// (1285 against 980 thousand, docs/dynamics.md). 0.1, the former default: FIRE's states are
  /// those of before, bit for bit.
  static constexpr double md_step_fraction = 0.1;
  static constexpr int delay = 20;                 ///< N_delay: downhill steps before dt grows
  static constexpr double grow = 1.1;              ///< f_inc
  static constexpr double shrink = 0.5;            ///< f_dec
  static constexpr double alpha_start = 0.25;      ///< alpha_start
  static constexpr double alpha_shrink = 0.99;     ///< f_alpha
  /// dt_max / dt_MD: Guenole's 10, 1.0 sqrt(m*/K_N) of the stiffest contact; velocity Verlet on a
  /// grain with z = 6 such contacts
  /// is stable below 2 sqrt(m/(z K_N)) ~ 0.8-1.2 sqrt(m*/K_N) (m between m* and 2 m*), so the
  /// longest step can be unstable for the stiffest modes: FIRE's power test sees the energy
  /// rise and halves the step: stability rests on that test, not on a margin. Most contacts are
  /// softer than the stiffest (K_N ~ F^(1/3)), and on DHi from the gas 10 took 39 % fewer
  /// steps than the 5 of before (1000 grains, seeds 1-3: 76-90 thousand against 97-176; 4000
  /// grains: 129-146 against 210; docs/dynamics.md).
  static constexpr double largest_step = 10.0;
  static constexpr double smallest_step = 0.02;    ///< dt_min / dt_MD
  /// The cell's strain in one step, at most this fraction of a contact's overlap under the
  /// reference stress, (sigma_ref / E~)^(2/3), whatever the dynamics' rate cap. That cap follows
  /// from the inertia number, a physical rate that would
  /// make FIRE compress a gas as slowly as the dynamics does; FIRE's path is fictitious, and
  /// what keeps it stable is that no step presses a contact by more than a fraction of the
  /// overlap it will carry. 0.25 and 1 both gave a 1000-grain DHi in the seed's class, 0.25 in
  /// fewer steps (one sample each, straight to 10 kPa: 274 000 against 394 400; docs/dynamics.md).
  static constexpr double cell_step = 0.25;
  /// A grain's displacement in one step, at most this fraction of the smallest radius (the
  /// step is shortened for that step; LAMMPS' dmax).
  static constexpr double largest_displacement = 0.1;
};

/// What FIRE carries from step to step (stored in checkpoints, run/fire_*).
struct FireState {
  bool active = false;
  double alpha = FireParameters::alpha_start;
  double step_scale = 1.0;           ///< dt / dt_MD
  std::int64_t downhill_steps = 0;   ///< consecutive steps with P > 0
  std::int64_t steps = 0;            ///< steps since the minimisation started
  std::int64_t uphill_steps = 0;     ///< steps with P <= 0 so far (reported)
};

}  // namespace granet::dynamics
