#pragma once
// The oedometric loading path of the seed (Sec. II.A): sigma_11 raised level by level with
// eps22 = eps33 = 0, equilibrium and a short stabilization at each level, then lowered back.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/dynamics/checkpoint.hpp"
#include "granet/dynamics/relaxation.hpp"

namespace granet::dynamics {

struct CompressionOptions {
  std::vector<double> levels;  ///< sigma_11 of the loading branch [Pa], in order
  bool unload = false;         ///< then back down through the same levels
  /// Inertia number capping the strain rate while a level is reached, as in preparation.
  double inertia = 1e-3;
  /// The seed's "small creep phase": after equilibrium, this many steps more at fixed stress,
  /// then equilibrium again, so that friction mobilization relaxes before the state is stored.
  std::int64_t stabilization_steps = 2000;
  /// Hold the shear strains (the cell does not tilt) instead of imposing zero shear stress.
  bool fixed_shear = false;
  EquilibriumCriteria criteria;
  std::int64_t max_steps_per_level = 50'000'000;
  /// Cundall damping 0.3 by default, as in the frictional stages of the preparation.
  EngineParameters parameters;
  CompressionOptions() { parameters.local_damping = 0.3; }
};

/// One stored state of the path, with what the engine knows of it.
struct PathState {
  PackingState state;
  double sigma1 = 0.0;
  bool loading = true;
  bool converged = false;
  std::int64_t steps = 0;
  double seconds = 0.0;
  double near_coulomb_fraction = 0.0;  ///< contacts with |F_T| >= 0.99 mu F_N; 0 without friction
};

/// sigma_1 levels from 10^first to 10^last [Pa], `per_decade` per decade (both ends included).
std::vector<double> levels_by_decades(double first, double last, int per_decade);
/// The seed's path: 10 kPa to 31.2 MPa in ten geometric steps (about three per decade).
std::vector<double> seed_levels();

using LevelProgress = std::function<void(double sigma1, const Engine&, const EquilibriumReport&)>;
/// Called with each state as soon as it is stored (for writing the series as it grows).
using StateSink = std::function<void(const PathState&)>;

/// Runs the path from `start` (its contacts and tangential history are kept). Resumed, it
/// starts at the checkpoint's level and returns (and sinks) the states from that level on;
/// `first_level_of` tells which that is before the run (resumed_path_level).
std::vector<PathState> oedometric_path(const Packing& start, const CompressionOptions& options,
                                       const LevelProgress& progress = {}, const StateSink& sink = {},
                                       const ProtocolCheckpoints& checkpoints = {});

/// The index in the path (0 = the first loading level) of the level a checkpoint of
/// `oedometric_path` resumes at; the states of the levels before it were stored before it.
std::size_t resumed_path_level(const std::string& checkpoint_path);

}  // namespace granet::dynamics
