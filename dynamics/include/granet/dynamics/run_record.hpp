#pragma once
// One description per persisted struct. A checkpoint and a run record are `run/` attributes of a
// granet HDF5 state (PackingState::run_numbers, docs/hdf5_schema.md); each struct that goes
// there is described once, by a table of {attribute name, member, presence}, and both the
// writing and the reading are generated from that table, so the two sides cannot drift apart:
// - a field added to a struct and not to its table does not compile (the table's row count is
//   checked against the struct's field count), so every field is either stored or explicitly
//   `not_stored`;
// - reading a state that lacks a required attribute throws InputError naming it.
// The attribute names are those of docs/hdf5_schema.md, so files written before these tables
// existed read unchanged.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "granet/core/packing.hpp"
#include "granet/dynamics/cell_control.hpp"
#include "granet/dynamics/engine_parameters.hpp"
#include "granet/dynamics/fire.hpp"
#include "granet/dynamics/relaxation.hpp"

namespace granet::dynamics {

/// What an engine carries beyond its packing, parameters and control, so that a resumed
/// engine continues bitwise (written by `Engine::state()`, read by `Engine::resume`).
struct EngineRunScalars {
  double friction = 0.0;               ///< current friction coefficient (protocols change it)
  double time_step = 0.0;              ///< [s], the step in use
  std::size_t neighbour_rebuilds = 0;  ///< rebuilds so far
};

enum class Presence {
  required,    ///< reading a state without it is an error
  optional,    ///< absent in files of older versions: the reader keeps its starting value
  not_stored,  ///< deliberately not persisted (say why at the row): the reader keeps its value
};

/// One row of a table: a member and the attribute that holds it. Numbers are stored as
/// float64; flags as 0/1; integers exactly (|n| < 2^53); a Vector3d as NAME_1..NAME_3; a
/// Matrix3d as NAME_11..NAME_33; the three controls as NAME_1..NAME_3 (1 = stress-controlled);
/// a nested EquilibriumCriteria under the names of its own table (NAME unused).
template <class Struct, class Member>
struct RecordField {
  const char* name;
  Member Struct::*member;
  Presence presence = Presence::required;
  /// The name in files written before a rename, read when `name` is absent.
  const char* former_name = nullptr;
};

template <class Struct, class Member>
constexpr RecordField<Struct, Member> field(const char* name, Member Struct::*member,
                                            Presence presence = Presence::required, const char* former_name = nullptr) {
  return {name, member, presence, former_name};
}

/// The table of a persisted struct: `Record<Struct>::fields`, a tuple of RecordFields, one per
/// field of the struct in order (run_record.cpp checks the count).
template <class Struct>
struct Record;

template <>
struct Record<EngineParameters> {
  static constexpr auto fields = std::make_tuple(
      field("normal_damping", &EngineParameters::normal_damping),
      field("tangential_damping", &EngineParameters::tangential_damping),
      // Optional: files written before the switch lack it (the rescale on).
      field("tangential_unloading_rescale", &EngineParameters::tangential_unloading_rescale, Presence::optional),
      field("local_damping", &EngineParameters::local_damping, Presence::required, "global_damping"),
      field("time_step_fraction", &EngineParameters::time_step_fraction),
      field("skin_fraction", &EngineParameters::skin_fraction),
      field("cell_mass_factor", &EngineParameters::cell_mass_factor),
      field("cell_damping", &EngineParameters::cell_damping),
      field("max_strain_rate", &EngineParameters::max_strain_rate),
      field("reference_stress", &EngineParameters::reference_stress),
      // Optional: files written before the threaded force loop lack it (they ran serially).
      field("threads", &EngineParameters::threads, Presence::optional));
};

template <>
struct Record<CellControl> {
  static constexpr auto fields = std::make_tuple(field("control_stress_controlled", &CellControl::mode),
                                                 field("control_stress", &CellControl::stress),
                                                 field("control_strain_rate", &CellControl::strain_rate),
                                                 // Optional: files written before shear-stress
                                                 // control lack them (the shear strains held).
                                                 field("control_shear_stress_controlled", &CellControl::shear_mode,
                                                       Presence::optional),
                                                 field("control_shear_stress", &CellControl::shear_stress,
                                                       Presence::optional));
};

template <>
struct Record<EngineRunScalars> {
  static constexpr auto fields = std::make_tuple(field("friction", &EngineRunScalars::friction),
                                                 field("time_step", &EngineRunScalars::time_step),
                                                 field("neighbour_rebuilds", &EngineRunScalars::neighbour_rebuilds));
};

template <>
struct Record<FireState> {
  // Written only while FIRE runs (checkpoints of a minimisation); a state without run/fire_active
  // is not minimising, and the engine does not read the rest.
  static constexpr auto fields = std::make_tuple(
      field("fire_active", &FireState::active), field("fire_alpha", &FireState::alpha),
      field("fire_step_scale", &FireState::step_scale), field("fire_downhill_steps", &FireState::downhill_steps),
      field("fire_steps", &FireState::steps), field("fire_uphill_steps", &FireState::uphill_steps));
};

template <>
struct Record<EquilibriumCriteria> {
  static constexpr auto fields = std::make_tuple(
      field("criterion_force", &EquilibriumCriteria::force), field("criterion_torque", &EquilibriumCriteria::torque),
      field("criterion_stress", &EquilibriumCriteria::stress), field("criterion_kinetic", &EquilibriumCriteria::kinetic));
};

template <>
struct Record<RelaxationOptions> {
  static constexpr auto fields = std::make_tuple(
      field("", &RelaxationOptions::criteria),
      // The step limit is the resuming command's: a resumed run may be given more steps.
      field("relax_max_steps", &RelaxationOptions::max_steps, Presence::not_stored),
      field("relax_check_interval", &RelaxationOptions::check_interval),
      field("relax_consecutive_checks", &RelaxationOptions::consecutive_checks),
      // Newer than the relaxations it describes: a file without it did not refresh.
      field("relax_refresh_time_step", &RelaxationOptions::refresh_time_step, Presence::optional));
};

template <>
struct Record<RelaxationProgress> {
  static constexpr auto fields = std::make_tuple(field("relax_consecutive_met", &RelaxationProgress::consecutive_met));
};

template <>
struct Record<EquilibriumReport> {
  static constexpr auto fields = std::make_tuple(
      field("equilibrium_force_imbalance", &EquilibriumReport::force_imbalance),
      field("equilibrium_torque_imbalance", &EquilibriumReport::torque_imbalance),
      field("equilibrium_stress_error", &EquilibriumReport::stress_error),
      field("equilibrium_kinetic_ratio", &EquilibriumReport::kinetic_ratio),
      field("equilibrium_force_met", &EquilibriumReport::force_met),
      field("equilibrium_torque_met", &EquilibriumReport::torque_met),
      field("equilibrium_stress_met", &EquilibriumReport::stress_met),
      field("equilibrium_kinetic_met", &EquilibriumReport::kinetic_met),
      // Optional: files written before these three were added lack them.
      field("equilibrium_force_carrying_grains", &EquilibriumReport::force_carrying_grains, Presence::optional),
      field("equilibrium_contacts", &EquilibriumReport::contacts, Presence::optional),
      field("equilibrium_mean_normal_force", &EquilibriumReport::mean_normal_force, Presence::optional));
};

/// Calls `fn(row)` for each row of the table of `Struct`, in order.
template <class Struct, class Fn>
void for_each_field(Fn&& fn) {
  std::apply([&](const auto&... rows) { (fn(rows), ...); }, Record<Struct>::fields);
}

/// Every struct that has a table, for the code (and the tests) that treat them all alike.
using PersistedRecords = std::tuple<EngineParameters, CellControl, EngineRunScalars, FireState, EquilibriumCriteria,
                                    RelaxationOptions, RelaxationProgress, EquilibriumReport>;

/// Writes every stored field of `value` into `state.run_numbers`.
template <class Struct>
void write_record(const Struct& value, PackingState& state);

/// Reads a `Struct` from `state.run_numbers`, starting from `start` (which keeps the optional
/// fields that are absent and the fields not stored). `where` names the source in errors
/// ("FILE: run/NAME: missing").
template <class Struct>
Struct read_record(const PackingState& state, const std::string& where, Struct start = Struct{});

/// The attribute names the table of `Struct` writes (components expanded) of that presence.
template <class Struct>
std::vector<std::string> record_attributes(Presence presence);

}  // namespace granet::dynamics
