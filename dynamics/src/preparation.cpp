#include "granet/dynamics/preparation.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

#include "granet/core/error.hpp"
#include "granet/dynamics/granular_gas.hpp"

namespace granet::dynamics {
namespace {

struct Protocol {
  char density;      ///< 'D' dense, 'L' loose
  char coordination; ///< 'H' high, 'L' low
  bool oedometric;
};

Protocol parse(const std::string& name) {
  const auto& names = preparation_states();
  GRANET_REQUIRE(std::find(names.begin(), names.end(), name) != names.end(),
                 "prepare: unknown state '" + name + "' (expected DHi, DHo, DLi, DLo, LLi or LLo)");
  return {name[0], name[1], name[2] == 'o'};
}

CellControl target(const Protocol& p, double sigma1) {
  return p.oedometric ? CellControl::oedometric(sigma1) : CellControl::isotropic(sigma1);
}

}  // namespace

const std::vector<std::string>& preparation_states() {
  static const std::vector<std::string> names{"DHi", "DHo", "DLi", "DLo", "LLi", "LLo"};
  return names;
}

PreparationResult prepare(const PreparationOptions& o, const StageProgress& progress) {
  const Protocol protocol = parse(o.state);
  GRANET_REQUIRE(std::isfinite(o.sigma1) && o.sigma1 > 0.0, "prepare: sigma1 must be positive");
  GRANET_REQUIRE(o.inertia > 0.0 && o.inertia <= 1.0, "prepare: the inertia number must lie in (0, 1]");
  GRANET_REQUIRE(o.dilation > 0.0 && o.dilation < 0.1, "prepare: the dilation must lie in (0, 0.1)");
  GRANET_REQUIRE(o.agitation >= 0.0 && std::isfinite(o.agitation), "prepare: the agitation must be finite and >= 0");
  std::mt19937_64 rng(o.seed);
  GasOptions gas;
  gas.n = o.n;
  gas.smallest_diameter = o.smallest_diameter;
  gas.solid_fraction = o.gas_solid_fraction;
  gas.material = o.material;
  Packing start = granular_gas(gas, rng);
  const double mean_diameter = std::accumulate(start.diameter.begin(), start.diameter.end(), 0.0) / start.n_grains();
  const double rate_cap = o.inertia / (mean_diameter * std::sqrt(o.material.density / o.sigma1));

  EngineParameters parameters = o.parameters;
  parameters.max_strain_rate = rate_cap;
  parameters.reference_stress = o.sigma1;
  const double final_friction = o.material.friction;
  Engine engine(start, parameters, target(protocol, o.sigma1));
  PreparationResult result;
  RelaxationOptions relaxation;
  relaxation.criteria = o.criteria;
  relaxation.max_steps = 0;

  auto run_stage = [&](const std::string& name, const std::string& description, double friction) {
    engine.set_friction(friction);
    engine.set_local_damping(friction > 0.0 ? o.frictional_damping : o.parameters.local_damping);
    relaxation.max_steps = engine.step_count() + o.max_steps_per_stage;
    const auto report = [&](const Engine& e, const EquilibriumReport& r) {
      if (progress) progress(name, e, r);
    };
    const std::int64_t first_step = engine.step_count();
    const auto begin = std::chrono::steady_clock::now();
    if (friction == 0.0 && o.settling_damping > 0.0) {
      // Frictionless: compress undamped until the stress is within 10 % of the target (the
      // packing has jammed near random close packing), then let it settle with Cundall damping,
      // which shortens the slow creep of a frictionless packing to its target stress without
      // changing its density (docs/preparation.md).
      RelaxationOptions jam = relaxation;
      jam.criteria.force = jam.criteria.torque = jam.criteria.kinetic = std::numeric_limits<double>::infinity();
      jam.criteria.stress = 0.1;
      relax(engine, jam, report);
      engine.set_local_damping(o.settling_damping);
    }
    RelaxationResult r = relax(engine, relaxation, report);
    r.steps = engine.step_count() - first_step;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    StageReport s;
    s.name = name;
    s.description = description;
    s.friction = friction;
    s.steps = r.steps;
    s.seconds = r.seconds;
    s.converged = r.converged;
    s.report = r.report;
    s.solid_fraction = engine.solid_fraction();
    result.stages.push_back(s);
  };

  const std::string how = protocol.oedometric ? "oedometric (sigma11 imposed, eps22 = eps33 = 0)" : "isotropic";
  if (protocol.density == 'L') {
    // LL: friction acts throughout; the gas jams loose.
    run_stage("compress", "gas compressed " + how + " with friction to equilibrium", final_friction);
  } else {
    // DH and DL start from the frictionless dense state (random close packing).
    run_stage("compress", "gas compressed " + how + " without friction to equilibrium", 0.0);
    if (protocol.coordination == 'H') {
      // DH: friction restored on the equilibrated frictionless state (no tangential force yet,
      // so it stays in equilibrium); a short check confirms it.
      run_stage("friction", "friction restored, equilibrium checked", final_friction);
    } else {
      // DL (after Agnolin & Roux's vibration-like procedure): dilate the dense frictionless
      // state so that its contacts open, shake every grain within its cage, and recompress with
      // friction; contacts re-form with friction at nearly the same density, fewer of them.
      Eigen::Matrix3d stretch = Eigen::Matrix3d::Zero();
      stretch(0, 0) = -o.dilation;
      if (!protocol.oedometric) stretch(1, 1) = stretch(2, 2) = -o.dilation;
      engine.stop_motion();
      engine.apply_strain(stretch);
      std::normal_distribution<double> normal(0.0, o.agitation * mean_diameter * rate_cap);
      engine.agitate([&] { return normal(rng); });
      run_stage("recompress", "dilated by " + std::to_string(o.dilation) +
                                  ", agitated (rms velocity " + std::to_string(o.agitation) +
                                  " <D> times the rate cap), recompressed " + how + " with friction",
                final_friction);
    }
  }
  result.converged = std::all_of(result.stages.begin(), result.stages.end(), [](const StageReport& s) { return s.converged; });

  PackingState& state = result.state;
  state = engine.state();
  state.label = o.state;
  state.run_texts["protocol"] = o.state;
  std::ostringstream stages;
  for (std::size_t k = 0; k < result.stages.size(); ++k) {
    const StageReport& s = result.stages[k];
    stages << (k ? "; " : "") << s.name << ": " << s.description << " (mu = " << s.friction
           << ", Cundall damping " << (s.friction > 0.0 ? o.frictional_damping : o.parameters.local_damping) << ", " << s.steps
           << " steps, " << (s.converged ? "equilibrium met" : "NOT met") << ")";
    state.run_numbers["stage_" + std::to_string(k) + "_steps"] = static_cast<double>(s.steps);
    state.run_numbers["stage_" + std::to_string(k) + "_solid_fraction"] = s.solid_fraction;
  }
  state.run_texts["stages"] = stages.str();
  state.run_numbers["seed"] = static_cast<double>(o.seed);
  state.run_numbers["sigma1"] = o.sigma1;
  state.run_numbers["inertia_number"] = o.inertia;
  state.run_numbers["frictional_damping"] = o.frictional_damping;
  state.run_numbers["strain_rate_cap"] = rate_cap;
  state.run_numbers["gas_solid_fraction"] = o.gas_solid_fraction;
  state.run_numbers["smallest_diameter"] = o.smallest_diameter;
  if (protocol.coordination == 'L' && protocol.density == 'D') {
    state.run_numbers["dilation"] = o.dilation;
    state.run_numbers["agitation"] = o.agitation;
  }
  std::ostringstream generator;
  generator << rng;
  state.run_texts["rng_state"] = generator.str();
  const EquilibriumReport& last = result.stages.back().report;
  record_equilibrium(state, last, result.converged && last.met());
  return result;
}

}  // namespace granet::dynamics
