// Blow-up detection (docs/dynamics.md, "When a run blows up"): an unstable run stops at the
// first step whose state is not physical, before anything is written, instead of running on to
// --max-steps and leaving a state that granet then refuses to read. Two symptoms, both checked
// after every step's forces: a non-finite value (a NaN that std::max in the criteria would drop
// silently), and a grain that moved more than its own radius in one step (the time step is far
// too long for the contact stiffness: a well-resolved step moves a grain by a small fraction
// of its overlap, itself ~1e-3 of its radius).
#include <cmath>
#include <cstdio>
#include <string>

#include "granet/core/error.hpp"
#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {
namespace {

bool finite(const Eigen::Vector3d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

void Engine::check_blow_up() const {
  // The message is only built on failure: this runs at every step.
  auto fail = [&](const std::string& what) {
    throw NumericalError("the DEM blew up at step " + std::to_string(step_ + 1) + ": " + what +
                         "; try a smaller --dt-fraction (now " + number(parameters_.time_step_fraction) + ")");
  };
  auto grain = [&](std::size_t k) { return "grain " + std::to_string(template_.id[k]); };
  if (!h_.allFinite() || !velocity_gradient_.allFinite()) fail("the cell is no longer finite");
  for (std::size_t k = 0; k < position_.size(); ++k) {
    // The spin too: a frictionless, undamped contact's force does not read it (contact_force.hpp),
    // so a non-finite spin would not show in the forces.
    if (!finite(position_[k]) || !finite(velocity_[k]) || !finite(spin_[k]))
      fail(grain(k) + " has a non-finite position, velocity or spin");
    if (!finite(force_[k]) || !finite(torque_[k])) fail(grain(k) + " has a non-finite force or torque");
    // This step's own motion (the drift), without the cell's affine part.
    const double moved = dt_ * velocity_[k].norm();
    if (moved > radius_[k])
      fail(grain(k) + " moved " + number(moved) + " m in one step, more than its radius " + number(radius_[k]) + " m");
  }
}

}  // namespace granet::dynamics
