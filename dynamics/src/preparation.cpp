#include "granet/dynamics/preparation.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>

#include "granet/core/error.hpp"
#include "granet/dynamics/checkpoint.hpp"
#include "granet/dynamics/granular_gas.hpp"
#include "granet/dynamics/run_record.hpp"

namespace granet::dynamics {
namespace {

// The protocols of docs/preparation.md as data: each is its loading (isotropic or oedometric,
// imposed throughout) and a list of stages, which one loop (`prepare`) runs in order. A stage
// is relaxed to equilibrium under the protocol's target; its damping follows from its friction
// (frictionless: undamped until jammed, then settling damping, or FIRE from the gas on;
// frictional: frictional damping).

/// The minimised frictionless stage jams the gas under kOverpressure times the target first,
/// to force and torque imbalances of kOverpressureTolerance, then relieves it to the target.
/// Minimised straight at 10 kPa (kappa ~ 39 000), a packing this close to jamming creeps: it
/// keeps rearranging and densifying under the barostat, z below 6, without settling (a
/// 4000-grain DHi: not in equilibrium after 0.67 M steps, 450 s); at 1 MPa it jams as a solid
/// and, relieved, settles near where it was (210 000 steps in all; 146 000 and 86 s with
/// FIRE's present dt_max). 10 MPa gave Phi 0.640, above the seed's 0.637-0.639; 100 kPa crept
/// too; a looser 0.1 crept after the relief (docs/preparation.md, "DH by minimisation").
constexpr double kOverpressure = 100.0;
constexpr double kOverpressureTolerance = 1e-2;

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
std::string compressed_without_friction(const PreparationOptions& o, const std::string& loading) {
  return o.minimise ? "gas minimised " + loading + " without friction (FIRE), jammed at " +
                          std::to_string(static_cast<int>(kOverpressure)) + " sigma1, relieved to equilibrium"
                    : "gas compressed " + loading + " without friction to equilibrium";
}
std::string friction_restored(const PreparationOptions&, const std::string&) {
  return "friction restored, equilibrium checked";
}
/// DL's dilation: along every axis, except DLo's with `axial_dilation` (along 1 only).
bool dilates_every_axis(bool oedometric, const PreparationOptions& o) { return !oedometric || !o.axial_dilation; }

const char* const kOedometricLoading = "oedometric (sigma11 imposed, eps22 = eps33 = 0)";
const char* const kIsotropicLoading = "isotropic";

std::string recompressed_after_agitation(const PreparationOptions& o, const std::string& loading) {
  // "along every axis" only where it is news: DLi's always was; DLo's former axial dilation was
  // described without a direction (and its states' descriptions stay as they were).
  const bool oedometric = loading == kOedometricLoading;
  return "dilated by " + std::to_string(o.dilation) +
         (oedometric && dilates_every_axis(oedometric, o) ? " along every axis" : "") +
         ", agitated (rms velocity " + std::to_string(o.agitation) + " <D> times the rate cap), recompressed " +
         loading + " with friction";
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

/// The protocol's target: sigma1 imposed isotropically or oedometrically, zero shear stress
/// (or the shear strains held).
CellControl protocol_control(const Protocol& p, const PreparationOptions& o) {
  const CellControl c = p.oedometric ? CellControl::oedometric(o.sigma1) : CellControl::isotropic(o.sigma1);
  return o.fixed_shear ? c.with_fixed_shear() : c;
}

CellControl overpressured(CellControl c) {
  c.stress *= kOverpressure;
  return c;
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

namespace {

/// Where the protocol's loop is, stored in each checkpoint: the stage, and within it the phase —
/// its preliminaries (DL's dilation and agitation, the stage's friction and damping) still to
/// do, the frictionless jamming (FIRE under the overpressure, or with --damped-dynamics the
/// undamped compression until the stress is within 10 % of the target), or the relaxation to
/// equilibrium.
struct StageCursor {
  enum Phase { begin = 0, jam = 1, settle = 2 };
  std::size_t stage = 0;
  int phase = begin;
  std::int64_t stage_first_step = 0;
  RelaxationProgress relax;
  /// FIRE steps of the stages finished so far, and how many of them went uphill.
  std::int64_t minimisation_steps = 0, uphill_steps = 0;
};

/// What a resumed preparation must share with the one that wrote the checkpoint.
OptionNumbers preparation_options(const PreparationOptions& o) {
  OptionNumbers n;
  const auto& names = preparation_states();
  n["prepare_state"] = static_cast<double>(std::find(names.begin(), names.end(), o.state) - names.begin());
  n["prepare_n"] = static_cast<double>(o.n);
  n["prepare_seed_low"] = static_cast<double>(o.seed & 0xffffffffu);  // exact, in two halves
  n["prepare_seed_high"] = static_cast<double>(o.seed >> 32);
  n["prepare_sigma1"] = o.sigma1;
  n["prepare_smallest_diameter"] = o.smallest_diameter;
  n["prepare_gas_solid_fraction"] = o.gas_solid_fraction;
  n["prepare_youngs_modulus"] = o.material.youngs_modulus;
  n["prepare_poisson_ratio"] = o.material.poisson_ratio;
  n["prepare_friction"] = o.material.friction;
  n["prepare_density"] = o.material.density;
  n["prepare_inertia"] = o.inertia;
  n["prepare_dilation"] = o.dilation;
  n["prepare_agitation"] = o.agitation;
  n["prepare_axial_dilation"] = o.axial_dilation;
  n["prepare_frictional_damping"] = o.frictional_damping;
  n["prepare_settling_damping"] = o.settling_damping;
  n["prepare_fixed_shear"] = o.fixed_shear;
  // 2: FIRE from the gas on, jammed under the overpressure; a checkpoint of the former
  // --minimise (1: FIRE once jammed, a different path) is refused rather than resumed.
  n["prepare_minimise"] = o.minimise ? 2.0 : 0.0;
  n["prepare_max_steps_per_stage"] = static_cast<double>(o.max_steps_per_stage);
  add_engine_options("prepare_", o.criteria, o.parameters, n);
  return n;
}

std::string stage_prefix(std::size_t k) { return "prepare_done_" + std::to_string(k) + "_"; }

/// The cursor, the stages finished so far and the random generator, into a checkpoint.
void write_progress(const StageCursor& c, const std::vector<StageReport>& done, const std::mt19937_64& rng,
                    PackingState& s) {
  s.run_numbers["prepare_cursor_stage"] = static_cast<double>(c.stage);
  s.run_numbers["prepare_cursor_phase"] = c.phase;
  s.run_numbers["prepare_cursor_stage_first_step"] = static_cast<double>(c.stage_first_step);
  s.run_numbers["prepare_minimisation_steps"] = static_cast<double>(c.minimisation_steps);
  s.run_numbers["prepare_minimisation_uphill_steps"] = static_cast<double>(c.uphill_steps);
  write_record(c.relax, s);
  for (std::size_t k = 0; k < done.size(); ++k) {
    s.run_numbers[stage_prefix(k) + "steps"] = static_cast<double>(done[k].steps);
    s.run_numbers[stage_prefix(k) + "converged"] = done[k].converged;
    s.run_numbers[stage_prefix(k) + "solid_fraction"] = done[k].solid_fraction;
    write_prefixed_report(done[k].report, stage_prefix(k), s);
  }
  std::ostringstream generator;
  generator << rng;
  s.run_texts["prepare_rng"] = generator.str();
}

}  // namespace

PreparationResult prepare(const PreparationOptions& o, const StageProgress& progress,
                          const ProtocolCheckpoints& checkpoints) {
  const Protocol& protocol = find_protocol(o.state);
  GRANET_REQUIRE(std::isfinite(o.sigma1) && o.sigma1 > 0.0, "prepare: sigma1 must be positive");
  GRANET_REQUIRE(o.inertia > 0.0 && o.inertia <= 1.0, "prepare: the inertia number must lie in (0, 1]");
  GRANET_REQUIRE(o.dilation > 0.0 && o.dilation < 0.1, "prepare: the dilation must lie in (0, 0.1)");
  GRANET_REQUIRE(o.agitation >= 0.0 && std::isfinite(o.agitation), "prepare: the agitation must be finite and >= 0");
  const OptionNumbers options = preparation_options(o);
  PreparationResult result;
  StageCursor cursor;
  std::mt19937_64 rng(o.seed);
  std::optional<Engine> resumed;
  if (checkpoints.resume) {
    const std::string& where = checkpoints.schedule.path;
    const PackingState checkpoint = read_checkpoint(where);
    const auto minimise = checkpoint.run_numbers.find("prepare_minimise");
    if (minimise != checkpoint.run_numbers.end() && minimise->second == 1.0)
      throw InputError(where + ": run/prepare_minimise: written by the former --minimise (FIRE once jammed), which "
                               "this version does not resume (its --minimise starts FIRE from the gas); prepare again");
    // The route of the frictionless stages is an option like the others, but its default
    // changed on 24 December 2026: say which flag resumes the checkpoint.
    if (minimise != checkpoint.run_numbers.end() && minimise->second != options.at("prepare_minimise"))
      throw InputError(where + ": run/prepare_minimise = " + std::to_string(static_cast<int>(minimise->second)) +
                       ": the checkpoint's frictionless stages are " +
                       (minimise->second == 0.0 ? "by the damped dynamics: resume it with --damped-dynamics"
                                                : "minimised by FIRE: resume it without --damped-dynamics"));
    require_same_options(checkpoint, options, where);
    const auto number = [&](const std::string& name) { return checkpoint_number(checkpoint, name, where, "prepare"); };
    cursor.stage = static_cast<std::size_t>(number("prepare_cursor_stage"));
    cursor.phase = static_cast<int>(number("prepare_cursor_phase"));
    cursor.stage_first_step = static_cast<std::int64_t>(number("prepare_cursor_stage_first_step"));
    cursor.relax = read_record<RelaxationProgress>(checkpoint, where);
    cursor.minimisation_steps = static_cast<std::int64_t>(number("prepare_minimisation_steps"));
    cursor.uphill_steps = static_cast<std::int64_t>(number("prepare_minimisation_uphill_steps"));
    GRANET_REQUIRE(cursor.stage < protocol.stages.size() && cursor.phase >= StageCursor::begin &&
                       cursor.phase <= StageCursor::settle,
                   where + ": run/prepare_cursor_*: outside the protocol");
    for (std::size_t k = 0; k < cursor.stage; ++k) {
      StageReport s;
      const Stage& stage = protocol.stages[k];
      s.name = stage.name;
      s.friction = stage.friction == StageFriction::final ? o.material.friction : 0.0;
      s.steps = static_cast<std::int64_t>(number(stage_prefix(k) + "steps"));
      s.converged = number(stage_prefix(k) + "converged") != 0.0;
      s.solid_fraction = number(stage_prefix(k) + "solid_fraction");
      s.report = read_prefixed_report(checkpoint, stage_prefix(k), where);
      result.stages.push_back(s);
    }
    const auto generator = checkpoint.run_texts.find("prepare_rng");
    GRANET_REQUIRE(generator != checkpoint.run_texts.end(), where + ": run/prepare_rng: missing");
    std::istringstream in(generator->second);
    in >> rng;
    GRANET_REQUIRE(!in.fail(), where + ": run/prepare_rng: not a generator state");
    resumed.emplace(Engine::resume(checkpoint, where));
  }
  const std::string how = protocol.oedometric ? kOedometricLoading : kIsotropicLoading;
  for (std::size_t k = 0; k < result.stages.size(); ++k)
    result.stages[k].description = protocol.stages[k].describe(o, how);

  // The grains: a new gas, or the checkpoint's (the same grains in the same order).
  std::optional<Packing> gas_start;
  if (!resumed) {
    GasOptions gas;
    gas.n = o.n;
    gas.smallest_diameter = o.smallest_diameter;
    gas.solid_fraction = o.gas_solid_fraction;
    gas.material = o.material;
    gas_start = granular_gas(gas, rng);
  }
  const std::vector<double> diameters = resumed ? resumed->packing().diameter : gas_start->diameter;
  const double mean_diameter = std::accumulate(diameters.begin(), diameters.end(), 0.0) / diameters.size();
  const double rate_cap = o.inertia / (mean_diameter * std::sqrt(o.material.density / o.sigma1));
  std::optional<Engine> fresh;
  if (!resumed) {
    EngineParameters parameters = o.parameters;
    parameters.max_strain_rate = rate_cap;
    parameters.reference_stress = o.sigma1;
    fresh.emplace(*gas_start, parameters, protocol_control(protocol, o));
  }
  Engine& engine = resumed ? *resumed : *fresh;
  const double final_friction = o.material.friction;
  Checkpointer checkpointer(checkpoints.schedule, [&](PackingState& s) {
    write_options(options, s);
    write_progress(cursor, result.stages, rng, s);
  });
  checkpointer.attach(engine);
  RelaxationOptions relaxation;
  relaxation.criteria = o.criteria;

  bool resuming = checkpoints.resume;
  for (std::size_t k = cursor.stage; k < protocol.stages.size(); ++k) {
    const Stage& stage = protocol.stages[k];
    const std::string name = stage.name;
    const double friction = stage.friction == StageFriction::final ? final_friction : 0.0;
    if (!resuming) cursor = StageCursor{k, StageCursor::begin, engine.step_count(), {}, cursor.minimisation_steps,
                                        cursor.uphill_steps};
    resuming = false;
    const auto report = [&](const Engine& e, const EquilibriumReport& r) {
      if (progress) progress(name, e, r);
    };
    const auto begin = std::chrono::steady_clock::now();
    if (cursor.phase == StageCursor::begin) {
      if (stage.before == BeforeStage::dilate_and_agitate) {
        Eigen::Matrix3d stretch = Eigen::Matrix3d::Zero();
        stretch(0, 0) = -o.dilation;
        if (dilates_every_axis(protocol.oedometric, o)) stretch(1, 1) = stretch(2, 2) = -o.dilation;
        engine.stop_motion();
        engine.apply_strain(stretch);
        std::normal_distribution<double> normal(0.0, o.agitation * mean_diameter * rate_cap);
        engine.agitate([&] { return normal(rng); });
      }
      engine.set_friction(friction);
      engine.set_local_damping(friction > 0.0 ? o.frictional_damping : o.parameters.local_damping);
      // The stage's kind, not its friction's value: with --mu 0 the stages with friction have
      // mu = 0 too, and stay what they are.
      const bool minimised = stage.friction == StageFriction::none && o.minimise;
      cursor.phase = minimised || (friction == 0.0 && o.settling_damping > 0.0) ? StageCursor::jam : StageCursor::settle;
      if (minimised) {
        // The whole frictionless stage minimised: FIRE takes the grains at rest (its first
        // step stops them anyway) and the cell at its own step (fire.hpp), from the gas to the
        // enthalpy minimum, jammed under the overpressure first. (The engine skips Cundall's
        // damping while minimising: it would fight FIRE's mixing.)
        engine.stop_motion();
        engine.set_minimisation(true);
        engine.set_control(overpressured(protocol_control(protocol, o)));
      }
    }
    relaxation.max_steps = cursor.stage_first_step + o.max_steps_per_stage;
    if (cursor.phase == StageCursor::jam) {
      RelaxationOptions jam = relaxation;
      jam.criteria.kinetic = std::numeric_limits<double>::infinity();
      if (engine.minimisation().active) {
        // Minimised: jam under the overpressure (a checkpoint keeps the engine's target), never
        // to stricter criteria than the user's own, then relieve it to the protocol's target.
        jam.criteria.force = std::max(kOverpressureTolerance, relaxation.criteria.force);
        jam.criteria.torque = std::max(kOverpressureTolerance, relaxation.criteria.torque);
        jam.criteria.stress = std::max(kOverpressureTolerance, relaxation.criteria.stress);
        relax(engine, jam, report, &cursor.relax);
        engine.set_control(protocol_control(protocol, o));
      } else {
        // Frictionless: compress undamped until the stress is within 10 % of the target (the
        // packing has jammed near random close packing), then let it settle with Cundall
        // damping, which shortens the slow creep of a frictionless packing to its target stress
        // without changing its density (docs/preparation.md).
        jam.criteria.force = jam.criteria.torque = std::numeric_limits<double>::infinity();
        jam.criteria.stress = 0.1;
        relax(engine, jam, report, &cursor.relax);
        engine.set_local_damping(o.settling_damping);
      }
      cursor.phase = StageCursor::settle;
      cursor.relax = {};
    }
    RelaxationResult r = relax(engine, relaxation, report, &cursor.relax);
    if (engine.minimisation().active) {
      cursor.minimisation_steps += engine.minimisation().steps;
      cursor.uphill_steps += engine.minimisation().uphill_steps;
      engine.set_minimisation(false);
    }
    StageReport s;
    s.name = name;
    s.description = stage.describe(o, how);
    s.friction = friction;
    s.steps = engine.step_count() - cursor.stage_first_step;
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    s.converged = r.converged;
    s.report = r.report;
    s.solid_fraction = engine.solid_fraction();
    result.stages.push_back(s);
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
  state.run_numbers["fixed_shear"] = o.fixed_shear ? 1.0 : 0.0;
  if (cursor.minimisation_steps > 0) {  // a frictionless stage was minimised
    state.run_numbers["minimised"] = 1.0;
    state.run_numbers["minimisation_steps"] = static_cast<double>(cursor.minimisation_steps);
    state.run_numbers["minimisation_uphill_steps"] = static_cast<double>(cursor.uphill_steps);
    state.run_numbers["minimisation_overpressure"] = kOverpressure;
  }
  if (agitates(protocol)) {
    state.run_numbers["dilation"] = o.dilation;
    state.run_numbers["agitation"] = o.agitation;
    if (protocol.oedometric) state.run_numbers["axial_dilation"] = o.axial_dilation ? 1.0 : 0.0;
  }
  std::ostringstream generator;
  generator << rng;
  state.run_texts["rng_state"] = generator.str();
  const EquilibriumReport& last = result.stages.back().report;
  record_equilibrium(state, last, result.converged && last.met());
  return result;
}

}  // namespace granet::dynamics
