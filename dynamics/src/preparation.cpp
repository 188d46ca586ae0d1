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

// The protocols of docs/preparation.md as data: each is its loading (isotropic or oedometric,
// imposed throughout) and a list of stages, which one loop (`prepare`) runs in order. A stage
// is relaxed to equilibrium under the protocol's target; its damping follows from its friction
// (frictionless: undamped until jammed, then settling damping; frictional: frictional damping).

enum class StageFriction { none, final };  ///< mu = 0, or the final state's mu
enum class BeforeStage { nothing, dilate_and_agitate };

struct Stage {
  const char* name;
  StageFriction friction;
  /// Done to the state before it is relaxed: DL's dilation of the dense state by
  /// `dilation`, every grain given a random velocity of rms `agitation` <D> times the rate cap.
  BeforeStage before;
  std::string (*describe)(const PreparationOptions&, const std::string& loading);
};

std::string compressed_with_friction(const PreparationOptions&, const std::string& loading) {
  return "gas compressed " + loading + " with friction to equilibrium";
}
std::string compressed_without_friction(const PreparationOptions&, const std::string& loading) {
  return "gas compressed " + loading + " without friction to equilibrium";
}
std::string friction_restored(const PreparationOptions&, const std::string&) {
  return "friction restored, equilibrium checked";
}
std::string recompressed_after_agitation(const PreparationOptions& o, const std::string& loading) {
  return "dilated by " + std::to_string(o.dilation) + ", agitated (rms velocity " + std::to_string(o.agitation) +
         " <D> times the rate cap), recompressed " + loading + " with friction";
}

// LL: friction acts throughout; the gas jams loose.
const Stage kCompressWithFriction{"compress", StageFriction::final, BeforeStage::nothing, compressed_with_friction};
// DH and DL start from the frictionless dense state (random close packing).
const Stage kCompressWithoutFriction{"compress", StageFriction::none, BeforeStage::nothing,
                                     compressed_without_friction};
// DH: friction restored on the equilibrated frictionless state (no tangential force yet, so it
// stays in equilibrium); a short check confirms it.
const Stage kRestoreFriction{"friction", StageFriction::final, BeforeStage::nothing, friction_restored};
// DL (after Agnolin & Roux's vibration-like procedure): dilate the dense frictionless state so
// that its contacts open, shake every grain within its cage, and recompress with friction;
// contacts re-form with friction at nearly the same density, fewer of them.
const Stage kRecompressAfterAgitation{"recompress", StageFriction::final, BeforeStage::dilate_and_agitate,
                                      recompressed_after_agitation};

struct Protocol {
  const char* name;
  bool oedometric;  ///< sigma_11 imposed with eps22 = eps33 = 0, else isotropic
  std::vector<Stage> stages;
};

const std::vector<Protocol>& protocols() {
  static const std::vector<Protocol> table{
      {"DHi", false, {kCompressWithoutFriction, kRestoreFriction}},
      {"DHo", true, {kCompressWithoutFriction, kRestoreFriction}},
      {"DLi", false, {kCompressWithoutFriction, kRecompressAfterAgitation}},
      {"DLo", true, {kCompressWithoutFriction, kRecompressAfterAgitation}},
      {"LLi", false, {kCompressWithFriction}},
      {"LLo", true, {kCompressWithFriction}},
  };
  return table;
}

const Protocol& find_protocol(const std::string& name) {
  for (const Protocol& p : protocols())
    if (p.name == name) return p;
  throw InputError("prepare: unknown state '" + name + "' (expected DHi, DHo, DLi, DLo, LLi or LLo)");
}

bool agitates(const Protocol& p) {
  return std::any_of(p.stages.begin(), p.stages.end(),
                     [](const Stage& s) { return s.before == BeforeStage::dilate_and_agitate; });
}

}  // namespace

const std::vector<std::string>& preparation_states() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Protocol& p : protocols()) out.push_back(p.name);
    return out;
  }();
  return names;
}

PreparationResult prepare(const PreparationOptions& o, const StageProgress& progress) {
  const Protocol& protocol = find_protocol(o.state);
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
  const CellControl target =
      protocol.oedometric ? CellControl::oedometric(o.sigma1) : CellControl::isotropic(o.sigma1);
  Engine engine(start, parameters, target);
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
  for (const Stage& stage : protocol.stages) {
    if (stage.before == BeforeStage::dilate_and_agitate) {
      Eigen::Matrix3d stretch = Eigen::Matrix3d::Zero();
      stretch(0, 0) = -o.dilation;
      if (!protocol.oedometric) stretch(1, 1) = stretch(2, 2) = -o.dilation;
      engine.stop_motion();
      engine.apply_strain(stretch);
      std::normal_distribution<double> normal(0.0, o.agitation * mean_diameter * rate_cap);
      engine.agitate([&] { return normal(rng); });
    }
    run_stage(stage.name, stage.describe(o, how), stage.friction == StageFriction::final ? final_friction : 0.0);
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
  state.run_integers["seed"] = o.seed;  // exact: a double keeps 53 of its 64 bits
  state.run_numbers["sigma1"] = o.sigma1;
  state.run_numbers["inertia_number"] = o.inertia;
  state.run_numbers["frictional_damping"] = o.frictional_damping;
  state.run_numbers["strain_rate_cap"] = rate_cap;
  state.run_numbers["gas_solid_fraction"] = o.gas_solid_fraction;
  state.run_numbers["smallest_diameter"] = o.smallest_diameter;
  if (agitates(protocol)) {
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
