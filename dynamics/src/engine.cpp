#include "granet/dynamics/engine.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "granet/core/error.hpp"
#include "granet/dynamics/tangential_law.hpp"

namespace granet::dynamics {
namespace {

constexpr double kPi = 3.14159265358979323846;

double sphere_mass(double diameter, double density) { return density * kPi * diameter * diameter * diameter / 6.0; }

/// The Frobenius norm of F - I: a bound on how much the affine part of the motion since the
/// last rebuild can have shortened a unit branch vector.
double affine_change(const Eigen::Matrix3d& deformation) {
  return (deformation - Eigen::Matrix3d::Identity()).norm();
}

}  // namespace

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
    pair_stiffness_[p] = overlap > 0.0 ? law_.tangential_stiffness(law_.normal_stiffness(pair_diameter_[p], overlap)) : 0.0;
  }
  update_time_step();
  dt_ = pending_dt_;
  compute_forces_without_history();  // constructing an engine does not advance the springs
}

void Engine::initialise(const Packing& packing) {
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
  double total_mass = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = packing.diameter[k];
    radius_[k] = 0.5 * d;
    mass_[k] = sphere_mass(d, material_.density);
    inverse_mass_[k] = 1.0 / mass_[k];
    inverse_inertia_[k] = 1.0 / (0.1 * mass_[k] * d * d);  // I = m D^2 / 10
    total_mass += mass_[k];
  }
  largest_radius_ = *std::max_element(radius_.begin(), radius_.end());
  smallest_radius_ = *std::min_element(radius_.begin(), radius_.end());
  skin_ = parameters_.skin_fraction * 2.0 * smallest_radius_;
  cell_mass_ = parameters_.cell_mass_factor * total_mass;
}

// ---- Neighbours ------------------------------------------------------------------------------

void Engine::rebuild_neighbours(bool wrap) {
  const std::size_t n = position_.size();
  const Cell cell(h_, origin_);
  const double reach = 2.0 * largest_radius_ + skin_;
  const Eigen::Vector3d widths = cell.widths();
  GRANET_REQUIRE(widths.minCoeff() > 2.0 * reach,
                 "engine: the cell (smallest width " + std::to_string(widths.minCoeff()) +
                     " m) must be wider than twice the largest diameter plus the skin (" + std::to_string(2.0 * reach) +
                     " m)");
  // Wrap grains into the cell; pair images follow (image' = image + w_i - w_j).
  std::vector<Eigen::Vector3i> shift(n, Eigen::Vector3i::Zero());
  if (wrap) {
    for (std::size_t k = 0; k < n; ++k)
      if (!cell.contains(position_[k])) position_[k] = cell.wrap(position_[k], &shift[k]);
  }
  // Bins over fractional coordinates, each at least `reach` wide.
  int dims[3];
  for (int d = 0; d < 3; ++d) dims[d] = std::max(1, static_cast<int>(std::floor(widths[d] / reach)));
  const std::size_t n_bins = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<std::array<int, 3>> bin_of(n);
  std::vector<std::size_t> count(n_bins + 1, 0);
  const Eigen::Matrix3d h_inverse = h_.inverse();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d s = h_inverse * (position_[k] - origin_);
    for (int d = 0; d < 3; ++d) {
      const double frac = s[d] - std::floor(s[d]);
      bin_of[k][d] = std::min(dims[d] - 1, static_cast<int>(frac * dims[d]));
    }
    ++count[(static_cast<std::size_t>(bin_of[k][0]) * dims[1] + bin_of[k][1]) * dims[2] + bin_of[k][2] + 1];
  }
  for (std::size_t b = 0; b < n_bins; ++b) count[b + 1] += count[b];
  std::vector<std::uint32_t> members(n);
  {
    std::vector<std::size_t> fill(count.begin(), count.end() - 1);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t b = (static_cast<std::size_t>(bin_of[k][0]) * dims[1] + bin_of[k][1]) * dims[2] + bin_of[k][2];
      members[fill[b]++] = static_cast<std::uint32_t>(k);
    }
  }
  std::vector<Pair> fresh;
  fresh.reserve(pairs_.size() + 8 * n);
  std::vector<std::size_t> bins;
  std::vector<Pair> row;
  for (std::size_t i = 0; i < n; ++i) {
    bins.clear();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int b0 = ((bin_of[i][0] + dx) % dims[0] + dims[0]) % dims[0];
          const int b1 = ((bin_of[i][1] + dy) % dims[1] + dims[1]) % dims[1];
          const int b2 = ((bin_of[i][2] + dz) % dims[2] + dims[2]) % dims[2];
          bins.push_back((static_cast<std::size_t>(b0) * dims[1] + b1) * dims[2] + b2);
        }
    std::sort(bins.begin(), bins.end());
    bins.erase(std::unique(bins.begin(), bins.end()), bins.end());
    row.clear();
    for (std::size_t b : bins) {
      for (std::size_t m = count[b]; m < count[b + 1]; ++m) {
        const std::uint32_t j = members[m];
        if (j <= i) continue;
        Eigen::Vector3i image;
        const Eigen::Vector3d r = cell.min_image(position_[j] - position_[i], &image);
        const double cutoff = radius_[i] + radius_[j] + skin_;
        if (r.squaredNorm() < cutoff * cutoff) row.push_back({static_cast<std::uint32_t>(i), j, image});
      }
    }
    std::sort(row.begin(), row.end(), [](const Pair& a, const Pair& b) { return a.j < b.j; });
    fresh.insert(fresh.end(), row.begin(), row.end());
  }
  // Carry the tangential history over: both lists are sorted by (i, j), and a pair is within
  // reach under one image only (the cell is wider than twice the reach).
  std::vector<Eigen::Vector3d> fresh_force(fresh.size(), Eigen::Vector3d::Zero());
  std::vector<double> fresh_stiffness(fresh.size(), 0.0);
  std::size_t old = 0;
  for (std::size_t p = 0; p < fresh.size() && old < pairs_.size(); ++p) {
    const auto key = std::make_pair(fresh[p].i, fresh[p].j);
    while (old < pairs_.size() && std::make_pair(pairs_[old].i, pairs_[old].j) < key) ++old;
    if (old < pairs_.size() && std::make_pair(pairs_[old].i, pairs_[old].j) == key) {
      const Eigen::Vector3i image = pairs_[old].image + shift[pairs_[old].i] - shift[pairs_[old].j];
      if (image == fresh[p].image) {
        fresh_force[p] = pair_force_[old];
        fresh_stiffness[p] = pair_stiffness_[old];
      }
    }
  }
  pairs_ = std::move(fresh);
  pair_force_ = std::move(fresh_force);
  pair_stiffness_ = std::move(fresh_stiffness);
  pair_normal_force_.assign(pairs_.size(), 0.0);
  // Constants of each pair, so that the force loop neither divides nor looks them up.
  pair_diameter_.resize(pairs_.size());
  pair_reduced_mass_.resize(pairs_.size());
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t i = pairs_[p].i, j = pairs_[p].j;
    pair_diameter_[p] = 4.0 * radius_[i] * radius_[j] / (radius_[i] + radius_[j]);  // d of eq. (1)
    pair_reduced_mass_[p] = 1.0 / (inverse_mass_[i] + inverse_mass_[j]);
  }
  reference_position_ = position_;
  reference_h_inverse_ = h_inverse;
  ++rebuilds_;
}

bool Engine::neighbours_stale() const {
  // A pair outside the list was farther apart than R_i + R_j + skin at the rebuild; it can only
  // touch once the grains' own displacements and the affine shortening together exceed the skin.
  const Eigen::Matrix3d deformation = h_ * reference_h_inverse_;
  double largest2 = 0.0;
  for (std::size_t k = 0; k < position_.size(); ++k) {
    const Eigen::Vector3d affine = origin_ + deformation * (reference_position_[k] - origin_);
    largest2 = std::max(largest2, (position_[k] - affine).squaredNorm());
  }
  return 2.0 * std::sqrt(largest2) + affine_change(deformation) * (2.0 * largest_radius_ + skin_) >= skin_;
}

// ---- Time step and cell --------------------------------------------------------------------

void Engine::update_time_step() {
  // fraction * min sqrt(m*/K_N) over the contacts of the new list (and over a reference contact
  // between the smallest grains, so that a gas, without contacts, still gets a sensible step).
  double reference = parameters_.reference_stress;
  if (reference <= 0.0) {
    reference = 1e4;
    for (int a = 0; a < 3; ++a)
      if (control_.stress_controlled(a)) reference = std::max(reference, control_.stress[a]);
  }
  const double d_small = 2.0 * smallest_radius_;
  // Overlap of a contact between small grains under `reference`: h/d ~ (sigma/E~)^(2/3).
  const double h_reference = d_small * std::pow(reference / law_.effective_modulus, 2.0 / 3.0);
  const double m_small = sphere_mass(d_small, material_.density) / 2.0;
  double smallest2 = m_small / law_.normal_stiffness(d_small, h_reference);
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t i = pairs_[p].i, j = pairs_[p].j;
    const Eigen::Vector3d r = position_[j] - position_[i] + h_ * pairs_[p].image.cast<double>();
    const double overlap = radius_[i] + radius_[j] - r.norm();
    if (overlap <= 0.0) continue;
    smallest2 = std::min(smallest2, pair_reduced_mass_[p] / law_.normal_stiffness(pair_diameter_[p], overlap));
  }
  pending_dt_ = parameters_.time_step_fraction * std::sqrt(smallest2);
}

void Engine::update_cell_rate() {
  // Piston equation of the cell length l_a of a stress-controlled direction:
  //   W d2(l_a)/dt2 = A_a (sigma_aa - imposed) - damping, A_a = Omega / l_a,
  // i.e. dL_aa/dt = Omega (sigma_aa - imposed) / (W l_a^2) - 2 zeta omega_a L_aa, with
  // omega_a^2 = Omega M_a / (W l_a^2) from the cell's current stiffness M_a (eq. in docs).
  const double omega_volume = volume();
  const Eigen::Vector3d widths = Cell(h_, origin_).widths();
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b)
      if (a != b) velocity_gradient_(a, b) = -control_.strain_rate(a, b);
    if (!control_.stress_controlled(a)) {
      velocity_gradient_(a, a) = -control_.strain_rate(a, a);
      continue;
    }
    const double l2 = widths[a] * widths[a];
    const double drive = omega_volume * (stress()(a, a) - control_.stress[a]) / (cell_mass_ * l2);
    const double omega = std::sqrt(std::max(0.0, omega_volume * cell_modulus_[a] / (cell_mass_ * l2)));
    double rate = (velocity_gradient_(a, a) + dt_ * drive) / (1.0 + 2.0 * parameters_.cell_damping * omega * dt_);
    rate = std::clamp(rate, -parameters_.max_strain_rate, parameters_.max_strain_rate);
    velocity_gradient_(a, a) = rate;
  }
}

// ---- Forces ----------------------------------------------------------------------------------

void Engine::compute_forces() {
  const std::size_t n = position_.size();
  for (std::size_t k = 0; k < n; ++k) {
    force_[k].setZero();
    torque_[k].setZero();
  }
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
  Eigen::Vector3d modulus = Eigen::Vector3d::Zero();
  const double e_tilde = law_.effective_modulus;
  const double alpha = law_.stiffness_ratio;
  const double mu = law_.friction;
  const double zeta_n = parameters_.normal_damping;
  const double zeta_t = parameters_.tangential_damping;
  const Eigen::Matrix3d& grad = velocity_gradient_;
  const bool deforming = !grad.isZero(0.0);
  // The cell stiffness only serves the piston of stress-controlled directions.
  const bool need_modulus = control_.stress_controlled(0) || control_.stress_controlled(1) || control_.stress_controlled(2);
  const double e_third = e_tilde / 3.0, e_half = 0.5 * e_tilde, damping_n = 2.0 * zeta_n;
  std::size_t sliding = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const std::size_t i = pairs_[p].i, j = pairs_[p].j;
    const Eigen::Vector3i& image = pairs_[p].image;
    Eigen::Vector3d r = position_[j] - position_[i];
    if (image[0] | image[1] | image[2]) r += h_ * image.cast<double>();
    const double sum_radii = radius_[i] + radius_[j];
    const double distance2 = r.squaredNorm();
    if (distance2 >= sum_radii * sum_radii) {
      if (pair_stiffness_[p] != 0.0) {  // the contact just opened: it forgets its history
        pair_stiffness_[p] = 0.0;
        pair_normal_force_[p] = 0.0;
        pair_force_[p].setZero();
      }
      continue;
    }
    const double distance = std::sqrt(distance2);
    const Eigen::Vector3d normal = r * (1.0 / distance);
    const double overlap = sum_radii - distance;
    const double root = std::sqrt(pair_diameter_[p] * overlap);
    const double kn = e_half * root;
    const double fn_elastic = e_third * root * overlap;
    const double kt = alpha * kn;
    // Lever arms R_i and R_j, as in the rigidity matrix (seed eq. A3), so that the DEM's
    // torque balance is the network's. (Arms to the mid-overlap point would differ by h/2,
    // which shifts torque balances by about (h/D)(F_T/F_N) z/2, the size of the equilibrium
    // threshold; the price is a relative velocity h |omega| under rigid rotation of a pair.)
    const double arm_i = radius_[i], arm_j = radius_[j];
    // Relative velocity of j with respect to i at the contact point, including the affine part
    // L r_ij of the cell's deformation (velocities are fluctuations about it).
    Eigen::Vector3d relative = velocity_[j] - velocity_[i] - (arm_i * spin_[i] + arm_j * spin_[j]).cross(normal);
    if (deforming) relative.noalias() += grad * r;
    const double normal_rate = relative.dot(normal);
    const double reduced_mass = pair_reduced_mass_[p];
    double fn = fn_elastic - damping_n * std::sqrt(reduced_mass * kn) * normal_rate;
    if (fn < 0.0) fn = 0.0;  // no attraction, even while separating fast
    const double twist = 0.5 * dt_ * (spin_[i] + spin_[j]).dot(normal);
    if (advance_tangential_force(pair_force_[p], pair_stiffness_[p], normal, twist, relative * dt_, kt,
                                 mu * fn_elastic))
      ++sliding;
    pair_normal_force_[p] = fn_elastic;
    Eigen::Vector3d contact_force = fn * normal + pair_force_[p];
    if (zeta_t > 0.0) {
      const Eigen::Vector3d tangential_rate = relative - normal_rate * normal;
      contact_force -= zeta_t * 2.0 * std::sqrt(reduced_mass * kt) * tangential_rate;
    }
    force_[j] += contact_force;
    force_[i] -= contact_force;
    const Eigen::Vector3d moment = normal.cross(contact_force);
    torque_[i] -= arm_i * moment;
    torque_[j] -= arm_j * moment;
    if (need_modulus) {  // the piston needs the stress and the cell stiffness at every step
      stress.noalias() += contact_force * r.transpose();
      modulus += kn * normal.cwiseProduct(r).cwiseAbs2();
    }
  }
  sliding_ = sliding;
  const double omega_volume = volume();
  if (need_modulus) {
    // Kinetic part of eq. (5), compressive like the contact part.
    for (std::size_t k = 0; k < n; ++k) stress.noalias() += mass_[k] * velocity_[k] * velocity_[k].transpose();
    stress_ = stress / omega_volume;
    stress_valid_ = true;
  } else {
    stress_valid_ = false;  // computed on demand by stress()
  }
  cell_modulus_ = modulus / omega_volume;
  if (parameters_.local_damping > 0.0) {
    const double lambda = parameters_.local_damping;
    for (std::size_t k = 0; k < n; ++k)
      for (int a = 0; a < 3; ++a) {
        // Cundall's local damping: oppose the force where it accelerates the grain.
        const double v = velocity_[k][a] + 0.5 * dt_ * force_[k][a] * inverse_mass_[k];
        const double w = spin_[k][a] + 0.5 * dt_ * torque_[k][a] * inverse_inertia_[k];
        force_[k][a] -= lambda * std::abs(force_[k][a]) * (v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0));
        torque_[k][a] -= lambda * std::abs(torque_[k][a]) * (w > 0.0 ? 1.0 : (w < 0.0 ? -1.0 : 0.0));
      }
  }
}

// ---- Integration -----------------------------------------------------------------------------

void Engine::kick(double half_step) {
  for (std::size_t k = 0; k < position_.size(); ++k) {
    velocity_[k] += half_step * inverse_mass_[k] * force_[k];
    spin_[k] += half_step * inverse_inertia_[k] * torque_[k];
  }
}

void Engine::step() {
  kick(0.5 * dt_);
  update_cell_rate();
  // Drift: the cell deforms by F = I + L dt, the grains with it, plus their own motion.
  const Eigen::Matrix3d deformation = Eigen::Matrix3d::Identity() + dt_ * velocity_gradient_;
  h_ = deformation * h_;
  for (std::size_t k = 0; k < position_.size(); ++k)
    position_[k] = origin_ + deformation * (position_[k] - origin_) + dt_ * velocity_[k];
  strain_ -= 0.5 * dt_ * (velocity_gradient_ + velocity_gradient_.transpose());
  if (neighbours_stale()) {
    rebuild_neighbours(/*wrap=*/true);
    update_time_step();
    if (rebuild_hook_) {
      inside_rebuild_hook_ = true;
      rebuild_hook_(*this);
      inside_rebuild_hook_ = false;
    }
  }
  finish_step();
}

void Engine::finish_step() {
  compute_forces();
  kick(0.5 * dt_);
  time_ += dt_;
  ++step_;
  dt_ = pending_dt_;
}

void Engine::run(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) step();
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
  for (double r : radius_) solid += 4.0 / 3.0 * kPi * r * r * r;
  return solid / volume();
}

std::size_t Engine::n_contacts() const {
  return static_cast<std::size_t>(std::count_if(pair_stiffness_.begin(), pair_stiffness_.end(),
                                                [](double k) { return k > 0.0; }));
}

double Engine::fraction_near_coulomb(double margin) const {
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
