#pragma once
// The seed's six initial states (DHi, DHo, DLi, DLo, LLi, LLo): documented sequences of engine
// stages that take a granular gas to an equilibrated packing under sigma_1 (docs/preparation.md).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/dynamics/checkpoint.hpp"
#include "granet/dynamics/relaxation.hpp"

namespace granet::dynamics {

struct PreparationOptions {
  std::string state = "DHi";  ///< DHi, DHo, DLi, DLo, LLi, LLo
  std::size_t n = 1000;
  std::uint64_t seed = 1;
  double sigma1 = 1e4;             ///< [Pa]; the seed's 10 kPa (kappa ~ 39000 for glass)
  double smallest_diameter = 1e-3; ///< D1 [m]; diameters in [D1, 1.2 D1]
  double gas_solid_fraction = 0.35;
  Material material;               ///< mu is the friction of the final state (0.3)
  /// Inertia number of the assembly: the strain rate of stress-controlled directions is capped
  /// at I / (<D> sqrt(rho / sigma_1)).
  double inertia = 1e-3;
  /// DL: homogeneous dilation (linear strain) of the frictionless dense state before it is
  /// agitated and recompressed with friction.
  double dilation = 1e-2;
  /// DLo: dilate along axis 1 only (granet's DLo until December 2026) instead of along every
  /// axis. Along every axis, as DLi, the oedometric recompression (eps22 = eps33 held) closes
  /// the lateral opening too by axial strain alone, three times as much of it, and the contacts
  /// re-form anisotropically (docs/preparation.md, "DLo").
  bool axial_dilation = false;
  /// DL: rms of the random velocity given to every grain, per component, in units of <D>
  /// times the strain-rate cap (so that grains cross their cages while recompressed).
  double agitation = 3.0;
  /// Cundall damping of the stages with friction (their slow creep to equilibrium needs it);
  /// frictionless stages run without, which lets them reach random close packing.
  double frictional_damping = 0.3;
  /// Cundall damping of a frictionless stage once it has jammed (stress within 10 % of the
  /// target); 0 keeps it undamped to the end.
  double settling_damping = 0.3;
  /// Hold the shear strains (the cell does not tilt) instead of imposing zero shear stress.
  bool fixed_shear = false;
  /// Frictionless stages (DH's, DL's first) minimised by FIRE 2.0 (fire.hpp) over the grains
  /// and the cell from the gas on (`settling_damping` unused then); false: compressed by the
  /// damped dynamics and settled with Cundall damping, the route until 24 December 2026
  /// (`granet prepare --damped-dynamics`), 3-70 times slower at 1000 grains (docs/preparation.md).
  bool minimise = true;
  EquilibriumCriteria criteria;
  std::int64_t max_steps_per_stage = 50'000'000;
  EngineParameters parameters;  ///< damping etc.; the strain-rate cap is set by `inertia`
};

struct StageReport {
  std::string name;
  std::string description;
  double friction = 0.0;
  std::int64_t steps = 0;
  double seconds = 0.0;
  bool converged = false;
  EquilibriumReport report;
  double solid_fraction = 0.0;
};

struct PreparationResult {
  PackingState state;  ///< final state, with the protocol and its parameters under run/
  std::vector<StageReport> stages;
  bool converged = false;  ///< every stage met its criteria
};

using StageProgress = std::function<void(const std::string& stage, const Engine&, const EquilibriumReport&)>;

/// Throws InputError for an unknown state name or bad parameters. With checkpoints, resumed
/// from one written by a run of the same options, it ends bitwise where that run would have;
/// the stages finished before the checkpoint are reported with their steps, not their seconds.
PreparationResult prepare(const PreparationOptions& options, const StageProgress& progress = {},
                          const ProtocolCheckpoints& checkpoints = {});

/// The six names, in the seed's order.
const std::vector<std::string>& preparation_states();

}  // namespace granet::dynamics
