// The engine's state in and out: packings, checkpoints (run/ attributes of a granet HDF5
// state, docs/hdf5_schema.md), and the equilibrium report.
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "granet/core/error.hpp"
#include "granet/core/rattlers.hpp"
#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {
namespace {

const char* const kAxis[3] = {"1", "2", "3"};

void put_parameters(std::map<std::string, double>& out, const EngineParameters& p) {
  out["normal_damping"] = p.normal_damping;
  out["tangential_damping"] = p.tangential_damping;
  out["global_damping"] = p.global_damping;
  out["time_step_fraction"] = p.time_step_fraction;
  out["skin_fraction"] = p.skin_fraction;
  out["cell_mass_factor"] = p.cell_mass_factor;
  out["cell_damping"] = p.cell_damping;
  out["max_strain_rate"] = p.max_strain_rate;
  out["reference_stress"] = p.reference_stress;
}

double take(const std::map<std::string, double>& in, const std::string& name) {
  const auto it = in.find(name);
  GRANET_REQUIRE(it != in.end(), "resume: the checkpoint lacks run/" + name);
  return it->second;
}

EngineParameters get_parameters(const std::map<std::string, double>& in) {
  EngineParameters p;
  p.normal_damping = take(in, "normal_damping");
  p.tangential_damping = take(in, "tangential_damping");
  p.global_damping = take(in, "global_damping");
  p.time_step_fraction = take(in, "time_step_fraction");
  p.skin_fraction = take(in, "skin_fraction");
  p.cell_mass_factor = take(in, "cell_mass_factor");
  p.cell_damping = take(in, "cell_damping");
  p.max_strain_rate = take(in, "max_strain_rate");
  p.reference_stress = take(in, "reference_stress");
  return p;
}

void put_control(std::map<std::string, double>& out, const CellControl& c) {
  for (int a = 0; a < 3; ++a) {
    out[std::string("control_stress_controlled_") + kAxis[a]] = c.stress_controlled(a) ? 1.0 : 0.0;
    out[std::string("control_stress_") + kAxis[a]] = c.stress[a];
    for (int b = 0; b < 3; ++b) out[std::string("control_strain_rate_") + kAxis[a] + kAxis[b]] = c.strain_rate(a, b);
  }
}

CellControl get_control(const std::map<std::string, double>& in) {
  CellControl c;
  for (int a = 0; a < 3; ++a) {
    c.mode[static_cast<std::size_t>(a)] =
        take(in, std::string("control_stress_controlled_") + kAxis[a]) != 0.0 ? Control::stress : Control::strain_rate;
    c.stress[a] = take(in, std::string("control_stress_") + kAxis[a]);
    for (int b = 0; b < 3; ++b) c.strain_rate(a, b) = take(in, std::string("control_strain_rate_") + kAxis[a] + kAxis[b]);
  }
  return c;
}

}  // namespace

std::string CellControl::describe() const {
  std::ostringstream out;
  for (int a = 0; a < 3; ++a) {
    if (a) out << ", ";
    if (stress_controlled(a))
      out << "sigma" << kAxis[a] << kAxis[a] << " = " << stress[a] << " Pa";
    else
      out << "strain rate" << kAxis[a] << kAxis[a] << " = " << strain_rate(a, a) << " /s";
  }
  return out.str();
}

void EngineParameters::validate() const {
  auto check = [](bool ok, const std::string& what) { GRANET_REQUIRE(ok, "engine parameters: " + what); };
  check(normal_damping >= 0.0 && std::isfinite(normal_damping), "normal damping must be finite and >= 0");
  check(tangential_damping >= 0.0 && std::isfinite(tangential_damping), "tangential damping must be finite and >= 0");
  check(global_damping >= 0.0 && global_damping < 1.0, "global damping must lie in [0, 1)");
  check(time_step_fraction > 0.0 && time_step_fraction <= 0.5, "time-step fraction must lie in (0, 0.5]");
  check(skin_fraction > 0.0 && skin_fraction <= 1.0, "skin fraction must lie in (0, 1]");
  check(cell_mass_factor > 0.0 && std::isfinite(cell_mass_factor), "cell mass factor must be finite and > 0");
  check(cell_damping >= 0.0 && std::isfinite(cell_damping), "cell damping must be finite and >= 0");
  check(max_strain_rate > 0.0, "maximum strain rate must be > 0");
  check(reference_stress >= 0.0 && std::isfinite(reference_stress), "reference stress must be finite and >= 0");
}

Engine::Engine(const PackingState& checkpoint, ResumeTag)
    : parameters_(get_parameters(checkpoint.run_numbers)),
      control_(get_control(checkpoint.run_numbers)),
      law_(checkpoint.packing.material),
      material_(checkpoint.packing.material) {
  parameters_.validate();
  initialise(checkpoint.packing);
  law_.friction = take(checkpoint.run_numbers, "friction");
  dt_ = take(checkpoint.run_numbers, "time_step");
  time_ = checkpoint.time;
  step_ = checkpoint.step;
  velocity_gradient_ = checkpoint.cell_rate;
  strain_ = checkpoint.strain;
  for (const StoredContact& c : checkpoint.packing.contacts) {
    GRANET_REQUIRE(c.i < c.j, "resume: checkpoint contacts must have i < j");
    pairs_.push_back({static_cast<std::uint32_t>(c.i), static_cast<std::uint32_t>(c.j), c.image});
    pair_force_.push_back(c.tangential_force);
    pair_stiffness_.push_back(c.tangential_stiffness);
  }
  rebuild_neighbours(/*wrap=*/false);
  rebuilds_ = static_cast<std::size_t>(take(checkpoint.run_numbers, "neighbour_rebuilds"));
  update_time_step();
  finish_step();  // the checkpoint was taken after a rebuild, in the middle of a step
}

Engine Engine::resume(const PackingState& checkpoint) {
  const auto found = checkpoint.run_texts.find("checkpoint");
  GRANET_REQUIRE(found != checkpoint.run_texts.end() && found->second == "after-rebuild",
                 "resume: the state is not a granet checkpoint (its run/checkpoint attribute is missing)");
  return Engine(checkpoint, ResumeTag{});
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
  for (int a = 0; a < 3; ++a)
    if (control_.stress_controlled(a)) s.imposed_stress(a, a) = control_.stress[a];
  put_parameters(s.run_numbers, parameters_);
  put_control(s.run_numbers, control_);
  s.run_numbers["friction"] = law_.friction;
  s.run_numbers["time_step"] = dt_;
  s.run_numbers["neighbour_rebuilds"] = static_cast<double>(rebuilds_);
  s.run_texts["control"] = control_.describe();
  if (inside_rebuild_hook_) s.run_texts["checkpoint"] = "after-rebuild";
  return s;
}

}  // namespace granet::dynamics
