#include "granet/dynamics/engine.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "granet/core/error.hpp"
#include "granet/core/grain_inertia.hpp"

namespace granet::dynamics {

Engine::Engine(const Packing& packing, const EngineParameters& parameters, const CellControl& control)
    : parameters_(parameters), control_(control), law_(packing.material), material_(packing.material) {
  parameters_.validate();
  initialise(packing);
  // History of stored contacts (a restart from a DEM state or another code's dump).
  pairs_.clear();
  for (const StoredContact& c : packing.contacts) {
    if (c.tangential_stiffness <= 0.0 && c.tangential_force.squaredNorm() == 0.0) continue;
    std::size_t i = c.i, j = c.j;
    Eigen::Vector3i image = c.image;
    Eigen::Vector3d force = c.tangential_force;
    if (i > j) {  // the engine keeps pairs with i < j; the force by j on i is the opposite
      std::swap(i, j);
      image = -image;
      force = -force;
    }
    pairs_.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), image});
    pair_force_.push_back(force);
    // Without a stored K_T the force is taken as the current spring's (no rescale at step 1).
    pair_stiffness_.push_back(c.tangential_stiffness > 0.0 ? c.tangential_stiffness
                                                           : std::numeric_limits<double>::infinity());
  }
  {
    std::vector<std::size_t> order(pairs_.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::tie(pairs_[a].i, pairs_[a].j) < std::tie(pairs_[b].i, pairs_[b].j);
    });
    std::vector<Pair> p;
    std::vector<Eigen::Vector3d> f;
    std::vector<double> k;
    for (std::size_t o : order) {
      p.push_back(pairs_[o]);
      f.push_back(pair_force_[o]);
      k.push_back(pair_stiffness_[o]);
    }
    pairs_ = std::move(p);
    pair_force_ = std::move(f);
    pair_stiffness_ = std::move(k);
  }
  rebuild_neighbours(/*wrap=*/true);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    if (!std::isinf(pair_stiffness_[p])) continue;
    // A stored force without its K_T: take the current spring's, so the first step does not rescale.
    const std::size_t i = pairs_[p].i, j = pairs_[p].j;
    const Eigen::Vector3d r = position_[j] - position_[i] + h_ * pairs_[p].image.cast<double>();
    const double overlap = radius_[i] + radius_[j] - r.norm();
    pair_stiffness_[p] = law_.respond(pair_diameter_[p], overlap).tangential_stiffness;
  }
  update_time_step();
  dt_ = pending_dt_;
  compute_forces_without_history();  // constructing an engine does not advance the springs
}

void Engine::initialise(const Packing& packing) {
  packing.require_every_stored_contact("the DEM engine");
  packing.validate("engine");
  template_ = packing;
  template_.contacts.clear();
  template_.has_contacts = false;
  const std::size_t n = packing.n_grains();
  GRANET_REQUIRE(n > 0, "engine: the packing has no grains");
  GRANET_REQUIRE(n < std::numeric_limits<std::uint32_t>::max(), "engine: too many grains");
  h_ = packing.cell.h();
  origin_ = packing.cell.origin();
  position_ = packing.position;
  velocity_ = packing.velocity;
  spin_ = packing.angular_velocity;
  force_.assign(n, Eigen::Vector3d::Zero());
  torque_.assign(n, Eigen::Vector3d::Zero());
  radius_.resize(n);
  mass_.resize(n);
  inverse_mass_.resize(n);
  inverse_inertia_.resize(n);
  inertia_.resize(n);
  double total_mass = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = packing.diameter[k];
    radius_[k] = 0.5 * d;
    mass_[k] = grain_mass(d, material_.density);
    inverse_mass_[k] = 1.0 / mass_[k];
    inertia_[k] = grain_moment_of_inertia(mass_[k], d);
    inverse_inertia_[k] = 1.0 / inertia_[k];
    total_mass += mass_[k];
  }
  largest_radius_ = *std::max_element(radius_.begin(), radius_.end());
  smallest_radius_ = *std::min_element(radius_.begin(), radius_.end());
  skin_ = parameters_.skin_fraction * 2.0 * smallest_radius_;
  cell_mass_ = parameters_.cell_mass_factor * total_mass;
  allocate_threads();
}

void Engine::set_control(const CellControl& control) { control_ = control; }

void Engine::set_max_strain_rate(double rate) {
  GRANET_REQUIRE(rate > 0.0, "engine: the strain-rate cap must be positive");
  parameters_.max_strain_rate = rate;
}

void Engine::set_local_damping(double fraction) {
  GRANET_REQUIRE(fraction >= 0.0 && fraction < 1.0, "engine: local damping must lie in [0, 1)");
  parameters_.local_damping = fraction;
}

void Engine::set_friction(double mu) {
  GRANET_REQUIRE(!std::isnan(mu) && mu >= 0.0, "engine: friction must be >= 0 (infinity: no sliding)");
  law_.friction = mu;
}

void Engine::apply_strain(const Eigen::Matrix3d& strain) {
  const Eigen::Matrix3d displacement_gradient = -0.5 * (strain + strain.transpose());
  // The springs take up the affine relative displacement (the grains are moved with it below,
  // so the next force evaluation sees the new geometry with this history).
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    if (pair_stiffness_[p] <= 0.0) continue;
    const std::size_t i = pairs_[p].i, j = pairs_[p].j;
    const Eigen::Vector3d r = position_[j] - position_[i] + h_ * pairs_[p].image.cast<double>();
    const Eigen::Vector3d normal = r.normalized();
    const Eigen::Vector3d du = displacement_gradient * r;
    pair_force_[p] -= pair_stiffness_[p] * (du - du.dot(normal) * normal);
  }
  const Eigen::Matrix3d deformation = Eigen::Matrix3d::Identity() + displacement_gradient;
  h_ = deformation * h_;
  for (auto& x : position_) x = origin_ + deformation * (x - origin_);
  strain_ += 0.5 * (strain + strain.transpose());
  rebuild_neighbours(/*wrap=*/true);
  update_time_step();
  dt_ = pending_dt_;
  compute_forces_without_history();
}

void Engine::compute_forces_without_history() {
  // Forces of the current geometry with the tangential springs as they are (no increment):
  // a zero-length step of the force loop.
  const double saved_dt = dt_;
  const auto saved_velocity = velocity_;
  const auto saved_spin = spin_;
  const Eigen::Matrix3d saved_gradient = velocity_gradient_;
  for (auto& v : velocity_) v.setZero();
  for (auto& w : spin_) w.setZero();
  velocity_gradient_.setZero();
  dt_ = 0.0;
  compute_forces();
  dt_ = saved_dt;
  velocity_ = saved_velocity;
  spin_ = saved_spin;
  velocity_gradient_ = saved_gradient;
}

void Engine::agitate(const std::function<double()>& draw) {
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (std::size_t k = 0; k < velocity_.size(); ++k) {
    for (int a = 0; a < 3; ++a) velocity_[k][a] += draw();
    momentum += mass_[k] * velocity_[k];
    total += mass_[k];
  }
  const Eigen::Vector3d drift = momentum / total;
  for (auto& v : velocity_) v -= drift;
}

void Engine::stop_motion() {
  for (auto& v : velocity_) v.setZero();
  for (auto& w : spin_) w.setZero();
  velocity_gradient_.setZero();
}

// ---- Observables -----------------------------------------------------------------------------

double Engine::volume() const { return h_.determinant(); }

const Eigen::Matrix3d& Engine::stress() const {
  if (stress_valid_) return stress_;
  // A strain-controlled cell does not need the stress at every step; here it is from the
  // elastic contact forces of the last step (the damping part, nil at rest, is left out) and
  // the kinetic part.
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    if (pair_stiffness_[p] <= 0.0) continue;
    const Eigen::Vector3d r = position_[pairs_[p].j] - position_[pairs_[p].i] + h_ * pairs_[p].image.cast<double>();
    sum.noalias() += (pair_normal_force_[p] * r.normalized() + pair_force_[p]) * r.transpose();
  }
  for (std::size_t k = 0; k < position_.size(); ++k) sum.noalias() += mass_[k] * velocity_[k] * velocity_[k].transpose();
  stress_ = sum / volume();
  stress_valid_ = true;
  return stress_;
}

double Engine::solid_fraction() const {
  double solid = 0.0;
  for (double r : radius_) solid += grain_volume(2.0 * r);
  return solid / volume();
}

std::size_t Engine::n_contacts() const {
  return static_cast<std::size_t>(std::count_if(pair_stiffness_.begin(), pair_stiffness_.end(),
                                                [](double k) { return k > 0.0; }));
}

double Engine::fraction_near_coulomb(double margin) const {
  // Without friction no contact is at a Coulomb limit (|F_T| = 0 = mu F_N is not sliding): as
  // n_sliding(), which counts none then.
  if (law_.friction == 0.0) return 0.0;
  std::size_t contacts = 0, near = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    if (pair_stiffness_[p] <= 0.0) continue;
    ++contacts;
    const double limit = law_.friction * pair_normal_force_[p];
    if (pair_force_[p].norm() >= (1.0 - margin) * limit) ++near;
  }
  return contacts ? static_cast<double>(near) / static_cast<double>(contacts) : 0.0;
}

}  // namespace granet::dynamics
