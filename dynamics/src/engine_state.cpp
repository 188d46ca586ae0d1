// The engine's state in and out: packings, checkpoints (run/ attributes of a granet HDF5
// state, docs/hdf5_schema.md).
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "granet/core/error.hpp"
#include "granet/core/rattlers.hpp"
#include "granet/dynamics/engine.hpp"
#include "granet/dynamics/run_record.hpp"

namespace granet::dynamics {
namespace {

const char* const kAxis[3] = {"1", "2", "3"};

}  // namespace

Eigen::Matrix3d CellControl::imposed_stress() const {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 3; ++a)
    if (stress_controlled(a)) s(a, a) = stress[a];
  for (int k = 0; k < 3; ++k)
    if (shear_stress_controlled(k)) s(kShearAxes[k][0], kShearAxes[k][1]) = s(kShearAxes[k][1], kShearAxes[k][0]) = shear_stress[k];
  return s;
}

std::string CellControl::describe() const {
  std::ostringstream out;
  auto component = [&](bool stress_imposed, int a, int b, double target) {
    if (a || b) out << ", ";
    if (stress_imposed)
      out << "sigma" << kAxis[a] << kAxis[b] << " = " << target << " Pa";
    else
      out << "strain rate" << kAxis[a] << kAxis[b] << " = " << strain_rate(a, b) << " /s";
  };
  for (int a = 0; a < 3; ++a) component(stress_controlled(a), a, a, stress[a]);
  for (int k = 0; k < 3; ++k)
    component(shear_stress_controlled(k), kShearAxes[k][0], kShearAxes[k][1], shear_stress[k]);
  return out.str();
}

void EngineParameters::validate() const {
  auto check = [](bool ok, const std::string& what) { GRANET_REQUIRE(ok, "engine parameters: " + what); };
  check(normal_damping >= 0.0 && std::isfinite(normal_damping), "normal damping must be finite and >= 0");
  check(tangential_damping >= 0.0 && std::isfinite(tangential_damping), "tangential damping must be finite and >= 0");
  check(local_damping >= 0.0 && local_damping < 1.0, "local damping must lie in [0, 1)");
  check(time_step_fraction > 0.0 && time_step_fraction <= 0.5, "time-step fraction must lie in (0, 0.5]");
  check(skin_fraction > 0.0 && skin_fraction <= 1.0, "skin fraction must lie in (0, 1]");
  check(cell_mass_factor > 0.0 && std::isfinite(cell_mass_factor), "cell mass factor must be finite and > 0");
  check(cell_damping >= 0.0 && std::isfinite(cell_damping), "cell damping must be finite and >= 0");
  check(max_strain_rate > 0.0, "maximum strain rate must be > 0");
  check(reference_stress >= 0.0 && std::isfinite(reference_stress), "reference stress must be finite and >= 0");
  check(threads <= 256, "threads must lie in [0, 256] (0 = automatic)");
}

namespace {

/// A checkpoint written before the force loop had threads lacks run/threads: it was serial, and
/// resumes so, bitwise.
EngineParameters serial_parameters() {
  EngineParameters p;
  p.threads = 1;
  return p;
}

}  // namespace

Engine::Engine(const PackingState& checkpoint, const std::string& where, ResumeTag)
    : parameters_(read_record<EngineParameters>(checkpoint, where, serial_parameters())),
      control_(read_record<CellControl>(checkpoint, where)),
      law_(checkpoint.packing.material),
      material_(checkpoint.packing.material) {
  parameters_.validate();
  // A checkpoint recording 0 (automatic) was written when that meant 2 threads from
  // kFormerAutoThreadsFrom grains on: it resumes on the count it ran with, bitwise.
  if (parameters_.threads == 0)
    parameters_.threads = checkpoint.packing.n_grains() >= EngineParameters::kFormerAutoThreadsFrom ? 2u : 1u;
  const EngineRunScalars run = read_record<EngineRunScalars>(checkpoint, where);
  if (checkpoint.run_numbers.count("fire_active")) fire_ = read_record<FireState>(checkpoint, where);
  initialise(checkpoint.packing);
  law_.friction = run.friction;
  dt_ = run.time_step;
  time_ = checkpoint.time;
  step_ = checkpoint.step;
  velocity_gradient_ = checkpoint.cell_rate;
  strain_ = checkpoint.strain;
  for (const StoredContact& c : checkpoint.packing.contacts) {
    GRANET_REQUIRE(c.i < c.j, where + ": checkpoint contacts must have i < j");
    pairs_.push_back({static_cast<std::uint32_t>(c.i), static_cast<std::uint32_t>(c.j), c.image});
    pair_force_.push_back(c.tangential_force);
    pair_stiffness_.push_back(c.tangential_stiffness);
  }
  rebuild_neighbours(/*wrap=*/false);
  rebuilds_ = run.neighbour_rebuilds;
  update_time_step();
  finish_step();  // the checkpoint was taken after a rebuild, in the middle of a step
}

Engine Engine::resume(const PackingState& checkpoint, const std::string& where) {
  const auto found = checkpoint.run_texts.find("checkpoint");
  GRANET_REQUIRE(found != checkpoint.run_texts.end() && found->second == "after-rebuild",
                 where + ": the state is not a granet checkpoint (its run/checkpoint attribute is missing)");
  return Engine(checkpoint, where, ResumeTag{});
}

Packing Engine::packing() const {
  Packing p = template_;
  p.cell = Cell(h_, origin_);
  p.material = material_;
  p.material.friction = law_.friction;
  p.position = position_;
  p.velocity = velocity_;
  p.angular_velocity = spin_;
  p.reported_force = force_;
  p.has_contacts = true;
  p.contacts.clear();
  for (std::size_t q = 0; q < pairs_.size(); ++q) {
    if (pair_stiffness_[q] <= 0.0) continue;
    StoredContact c;
    c.i = pairs_[q].i;
    c.j = pairs_[q].j;
    c.image = pairs_[q].image;
    c.tangential_force = pair_force_[q];
    c.tangential_stiffness = pair_stiffness_[q];
    c.tangential_displacement = -pair_force_[q] / pair_stiffness_[q];
    c.normal_force = pair_normal_force_[q];
    p.contacts.push_back(c);
  }
  // Outside a checkpoint, hand out grains inside the cell (images follow).
  if (!inside_rebuild_hook_) p.wrap_into_cell();
  return p;
}

PackingState Engine::state() const {
  PackingState s;
  s.packing = packing();
  s.step = step_;
  s.time = time_;
  s.strain = strain_;
  s.cell_rate = velocity_gradient_;
  const Eigen::Matrix3d imposed = control_.imposed_stress();
  for (int a = 0; a < 3; ++a)
    if (control_.stress_controlled(a)) s.imposed_stress(a, a) = imposed(a, a);
  for (int k = 0; k < 3; ++k)
    if (control_.shear_stress_controlled(k)) {
      const int a = kShearAxes[k][0], b = kShearAxes[k][1];
      s.imposed_stress(a, b) = s.imposed_stress(b, a) = imposed(a, b);
    }
  EngineParameters recorded = parameters_;
  recorded.threads = threads_;  // the count the run used, not "automatic"
  write_record(recorded, s);
  write_record(control_, s);
  write_record(EngineRunScalars{law_.friction, dt_, rebuilds_}, s);
  if (fire_.active) write_record(fire_, s);
  s.run_texts["control"] = control_.describe();
  if (inside_rebuild_hook_) s.run_texts["checkpoint"] = "after-rebuild";
  return s;
}

}  // namespace granet::dynamics
