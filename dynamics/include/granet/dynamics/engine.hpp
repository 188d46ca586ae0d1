#pragma once
// The DEM engine: frictional Hertz-Mindlin spheres in a periodic, homogeneously deforming
// cell, integrated by velocity Verlet (docs/dynamics.md). Deterministic: the same state and
// parameters (the thread count among them) give a bitwise-identical trajectory.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "granet/core/hertz_mindlin.hpp"
#include "granet/core/packing.hpp"
#include "granet/dynamics/cell_control.hpp"
#include "granet/dynamics/engine_parameters.hpp"
#include "granet/dynamics/fire.hpp"

namespace granet::dynamics {

namespace detail {
class SliceTeam;
/// The force loop's helper threads (force_loop.cpp), started at the first threaded step. A copy
/// of an engine starts its own: copying a handle gives an empty one.
struct SliceTeamHandle {
  SliceTeamHandle();
  ~SliceTeamHandle();
  SliceTeamHandle(const SliceTeamHandle&);
  SliceTeamHandle& operator=(const SliceTeamHandle&);
  SliceTeamHandle(SliceTeamHandle&&) noexcept;
  SliceTeamHandle& operator=(SliceTeamHandle&&) noexcept;
  std::unique_ptr<SliceTeam> team;
};
}  // namespace detail

class Engine {
public:
  /// Starts from a packing (its velocities, spins and stored tangential forces are kept).
  Engine(const Packing& packing, const EngineParameters& parameters, const CellControl& control);
  /// Resumes exactly from a checkpoint: a state taken by `state()` inside the rebuild hook.
  /// Parameters, control and friction come from the checkpoint; `where` names it in errors.
  static Engine resume(const PackingState& checkpoint, const std::string& where = "checkpoint");

  /// Called right after each neighbour rebuild, in the middle of a step, where `state()` is a
  /// checkpoint from which `resume` continues bitwise-identically. Empty: none.
  using RebuildHook = std::function<void(const Engine&)>;
  void set_rebuild_hook(RebuildHook hook) { rebuild_hook_ = std::move(hook); }

  /// Advances `steps` time steps.
  void run(std::int64_t steps);
  void step();

  void set_control(const CellControl& control);
  const CellControl& control() const { return control_; }
  /// Changes the friction coefficient (protocols switch it off and on); the tangential forces
  /// above the new Coulomb limit are capped at the next step.
  void set_friction(double mu);
  double friction() const { return law_.friction; }
  const EngineParameters& parameters() const { return parameters_; }
  /// Changes the strain-rate cap of stress-controlled directions (a path's levels differ).
  void set_max_strain_rate(double rate);
  /// Sets the time step from the contacts as they are now, as a neighbour rebuild does. The
  /// step otherwise follows the stiffest contact only at rebuilds, and a path's levels stiffen
  /// the contacts without one (Hertz: K_N ~ h^(1/2)); docs/dynamics.md, "Integration".
  void refresh_time_step();
  /// Changes Cundall's local damping (protocols use it in some stages only).
  void set_local_damping(double fraction);
  /// Turns the dynamics into FIRE 2.0 minimisation (fire.hpp) or back; each call starts FIRE
  /// afresh. Meant for frictionless stages: friction makes the energy path-dependent.
  void set_minimisation(bool on);
  const FireState& minimisation() const { return fire_; }

  /// Homogeneous strain applied at once (compression positive, tensor components): the cell
  /// and every grain move affinely, x -> x - E x, and the tangential springs take up the
  /// affine relative displacement of each contact (the probe of `granet probe`).
  void apply_strain(const Eigen::Matrix3d& strain);
  /// Zeroes every velocity, spin and the cell rate.
  void stop_motion();
  /// Adds to every velocity component a value drawn from `draw` (in grain order, components in
  /// order), then removes the mean velocity so the packing does not drift.
  void agitate(const std::function<double()>& draw);

  EquilibriumReport equilibrium(const EquilibriumCriteria& criteria) const;

  /// The current state as a packing with its contacts, and as a restartable state.
  Packing packing() const;
  PackingState state() const;

  /// Internal stress of eq. (5) with its kinetic part, compression positive [Pa].
  const Eigen::Matrix3d& stress() const;
  /// Cell matrix (columns are the cell vectors) and its velocity gradient.
  const Eigen::Matrix3d& cell_matrix() const { return h_; }
  const Eigen::Matrix3d& cell_rate() const { return velocity_gradient_; }
  /// Cumulated strain since the start (integral of -sym(L) dt; compression positive).
  const Eigen::Matrix3d& strain() const { return strain_; }
  double volume() const;
  double solid_fraction() const;
  std::int64_t step_count() const { return step_; }
  double time() const { return time_; }
  double time_step() const { return dt_; }
  std::size_t n_grains() const { return position_.size(); }
  std::size_t n_contacts() const;
  std::size_t n_sliding() const { return sliding_; }
  std::size_t n_neighbour_rebuilds() const { return rebuilds_; }
  /// Threads of the force loop (EngineParameters::threads resolved for this packing).
  unsigned n_threads() const { return threads_; }
  /// Fraction of contacts whose |F_T| is within `margin` of mu F_N; 0 without friction.
  double fraction_near_coulomb(double margin = 0.01) const;

private:
  struct Pair {
    std::uint32_t i, j;
    Eigen::Vector3i image;  ///< r_ij = x_j + h image - x_i
  };

  /// What one slice of the pairs adds to the cell's sums (reduced in slice order).
  struct PairSums {
    Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
    Eigen::Vector3d modulus = Eigen::Vector3d::Zero(), shear_modulus = Eigen::Vector3d::Zero();
    std::size_t sliding = 0;
  };

  struct ResumeTag {};
  Engine(const PackingState& checkpoint, const std::string& where, ResumeTag);
  void initialise(const Packing& packing);
  void rebuild_neighbours(bool wrap);
  bool neighbours_stale() const;
  void compute_forces();
  /// The pairs [begin, end) through the contact kernel: forces and torques summed into
  /// `force` and `torque` (zeroed first) in pair order, the cell's sums into `slice_sums`.
  void accumulate_pairs(std::size_t begin, std::size_t end, bool need_modulus, Eigen::Vector3d* force,
                        Eigen::Vector3d* torque, PairSums& slice_sums);
  /// Cundall's local damping of grain k.
  void damp_locally(std::size_t k);
  void allocate_threads();
  void compute_forces_without_history();
  void finish_step();
  void update_cell_rate();
  void update_time_step();
  /// The step of the next step: the pending one, or FIRE's multiple of its own.
  void take_pending_time_step();
  /// h/d of a contact under the reference stress, (sigma_ref / E~)^(2/3): the overlap scale
  /// of the time step (verlet_step.cpp) and of FIRE's cell step (cell_controller.cpp).
  double reference_overlap_strain() const;
  void kick(double half_step);
  /// F.v + T.omega over the grains plus Omega (sigma - sigma*) : L over the stress-controlled
  /// cell components [W].
  double power() const;
  /// FIRE's decision at the start of a step, and its velocity mixing (fire.cpp).
  void fire_check();
  void fire_mix();
  /// Shortens this step so that no grain moves more than FireParameters::largest_displacement
  /// of the smallest radius; throws NumericalError if that takes it below FIRE's smallest step
  /// (fire.cpp).
  void limit_fire_displacement();
  /// Throws NumericalError naming the step and grain when the state is no longer physical
  /// (blow_up_check.cpp).
  void check_blow_up() const;

  EngineParameters parameters_;
  CellControl control_;
  HertzMindlinLaw law_;
  Material material_;
  Packing template_;  ///< ids and other per-grain data carried through unchanged

  // Grains (structure of arrays).
  std::vector<Eigen::Vector3d> position_, velocity_, spin_, force_, torque_;
  std::vector<double> radius_, inverse_mass_, inverse_inertia_, mass_, inertia_;
  // Cell.
  Eigen::Matrix3d h_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d velocity_gradient_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d strain_ = Eigen::Matrix3d::Zero();
  double cell_mass_ = 0.0;
  Eigen::Vector3d cell_modulus_ = Eigen::Vector3d::Zero();  ///< sum K_N (n_a r_a)^2 / Omega
  Eigen::Vector3d cell_shear_modulus_ = Eigen::Vector3d::Zero();  ///< 2 sum K_N (n_a r_b)^2 / Omega, 23 31 12
  mutable Eigen::Matrix3d stress_ = Eigen::Matrix3d::Zero();
  mutable bool stress_valid_ = false;
  // Neighbour list with the tangential history of each pair.
  std::vector<Pair> pairs_;
  std::vector<Eigen::Vector3d> pair_force_;  ///< tangential force (by i on j)
  std::vector<double> pair_stiffness_;        ///< K_T at the last step; 0 = not in contact
  std::vector<double> pair_normal_force_;     ///< elastic F_N at the last step
  std::vector<double> pair_diameter_;         ///< d_ij of eq. (1)
  std::vector<double> pair_reduced_mass_;     ///< m_i m_j / (m_i + m_j)
  std::vector<Eigen::Vector3d> reference_position_;
  Eigen::Matrix3d reference_h_inverse_ = Eigen::Matrix3d::Identity();
  double skin_ = 0.0;
  double largest_radius_ = 0.0;
  double smallest_radius_ = 0.0;
  bool inside_rebuild_hook_ = false;
  RebuildHook rebuild_hook_;
  // Threads: slice s > 0 of the pairs sums into slice_force_[s - 1] (slice 0 into force_).
  unsigned threads_ = 1;
  std::vector<std::vector<Eigen::Vector3d>> slice_force_, slice_torque_;
  std::vector<PairSums> slice_sums_;
  detail::SliceTeamHandle team_;  ///< the threads_ - 1 helpers; none for one thread
  FireState fire_;
  // Time.
  double dt_ = 0.0;
  double pending_dt_ = 0.0;  ///< step to use from the next step on (set at rebuilds)
  double pending_fire_dt_ = 0.0;  ///< FIRE's dt_MD from the next step on (fire.hpp; set at rebuilds)
  double time_ = 0.0;
  std::int64_t step_ = 0;
  std::size_t sliding_ = 0;
  std::size_t rebuilds_ = 0;
};

}  // namespace granet::dynamics
