// FIRE 2.0 minimisation (fire.hpp): on a frictionless perturbed crystal, whose enthalpy has a
// minimum near the start, it reaches the equilibrium criteria under a whole imposed stress
// tensor (shear included, the cell tilting), lands where damped dynamics lands, and a run
// resumed from a checkpoint taken mid-minimisation ends bitwise as the uninterrupted one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <utility>

#include "granet/dynamics/granular_gas.hpp"
#include "granet/dynamics/relaxation.hpp"
#include "checkpointed_run.hpp"
#include "lattice_factory.hpp"

namespace granet::dynamics {
namespace {

constexpr double kPressure = 1e6;

Packing frictionless_crystal() {
  // 108 grains, diameters +-0.3 %, positions perturbed: the minimum is not the start.
  Packing p = testing::perturbed_fcc(3, 1e-3, 6e-4, 0.003, 2e-4, 7);
  p.material.friction = 0.0;
  return p;
}

CellControl sheared_target() {
  Eigen::Matrix<double, 6, 1> target;  // 11 22 33 23 31 12
  target << kPressure, 1.2 * kPressure, 0.9 * kPressure, -0.03 * kPressure, 0.0, 0.05 * kPressure;
  return CellControl::stress_tensor(target);
}

RelaxationOptions tight() {
  RelaxationOptions o;
  o.max_steps = 400000;
  o.criteria.force = o.criteria.torque = 1e-8;
  o.criteria.stress = 1e-8;
  return o;
}

TEST(Minimisation, ReachesTheCriteriaUnderAWholeStressTensor) {
  Engine engine(frictionless_crystal(), EngineParameters{}, sheared_target());
  engine.set_minimisation(true);
  const RelaxationResult r = relax(engine, tight());
  ASSERT_TRUE(r.converged) << "force " << r.report.force_imbalance << " stress " << r.report.stress_error
                           << " kinetic " << r.report.kinetic_ratio << " after " << r.steps;
  const Eigen::Matrix3d sigma = engine.stress();
  const Eigen::Matrix3d imposed = sheared_target().imposed_stress();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(sigma(a, b) / kPressure, imposed(a, b) / kPressure, 1e-6) << a << b;
  EXPECT_GT(std::abs(engine.cell_matrix()(0, 1)), 1e-8) << "the shear stress is reached by tilting the cell";
  // The first step is uphill by definition (at rest, P = 0); more than one: real restarts.
  EXPECT_GT(engine.minimisation().uphill_steps, 1) << "FIRE's restarts were exercised";
}

TEST(Minimisation, LandsWhereDampedDynamicsLands) {
  // The same minimum by two roads: FIRE, and the viscous + Cundall-damped dynamics that the
  // preparation uses without it. The cells agree to 1e-7 (the criteria's stress error, 1e-8 of
  // P, over a bulk modulus of ~1e2 P leaves ~1e-10 of strain: the rest is the soft modes').
  Engine fire(frictionless_crystal(), EngineParameters{}, CellControl::isotropic(kPressure));
  fire.set_minimisation(true);
  const RelaxationResult by_fire = relax(fire, tight());
  EngineParameters damped;
  damped.local_damping = 0.3;
  Engine dynamics(frictionless_crystal(), damped, CellControl::isotropic(kPressure));
  const RelaxationResult by_dynamics = relax(dynamics, tight());
  ASSERT_TRUE(by_fire.converged && by_dynamics.converged);
  EXPECT_LT((fire.cell_matrix() - dynamics.cell_matrix()).norm() / dynamics.cell_matrix().norm(), 1e-7);
  // The same minimum: the same contacts, carrying the same normal forces, except contacts at
  // the verge of opening (below 2e-3 of the mean force), which either road may leave shut or
  // open. Measured at the time step of 0.2 (the default since 24 December 2026): every force
  // agrees to 7e-4 of the mean, and one contact (grains 49-96) carries 1.3e-3 of the mean in
  // FIRE's state and is open in the dynamics', hence 1e-3 and 2e-3. (At 0.1 the forces agreed
  // to 1.5e-4, grain 25's weak contacts aside: the dynamics' longer step ends it on a
  // neighbouring minimum of this near-degenerate crystal, one whose forces differ by far less
  // than a different contact network's would, ~1e-1 of the mean.) (Positions
  // are a worse measure: a rigid translation is free, and the softest modes turn the criteria's
  // force imbalance into displacements of up to 1e-3 of a diameter.)
  const auto forces = [](const Packing& p) {
    std::map<std::pair<std::size_t, std::size_t>, double> by_pair;
    for (const StoredContact& c : p.contacts) by_pair[{c.i, c.j}] = c.normal_force;
    return by_pair;
  };
  const auto by_fire_pair = forces(fire.packing()), by_dynamics_pair = forces(dynamics.packing());
  double mean_force = 0.0;
  for (const auto& [pair, f] : by_dynamics_pair) mean_force += f / static_cast<double>(by_dynamics_pair.size());
  const auto expect_in = [&](const auto& from, const auto& other, const char* name) {
    for (const auto& [pair, f] : from) {
      const auto found = other.find(pair);
      const double other_force = found == other.end() ? 0.0 : found->second;
      if (f < 2e-3 * mean_force && other_force < 2e-3 * mean_force) continue;
      EXPECT_NEAR(f / mean_force, other_force / mean_force, 1e-3) << name << " " << pair.first << "-" << pair.second;
    }
  };
  expect_in(by_fire_pair, by_dynamics_pair, "FIRE's contact");
  expect_in(by_dynamics_pair, by_fire_pair, "the dynamics' contact");
  EXPECT_LT(by_fire.steps, by_dynamics.steps) << "FIRE " << by_fire.steps << " steps, dynamics " << by_dynamics.steps;
  std::printf("FIRE %lld steps, damped dynamics %lld steps\n", static_cast<long long>(by_fire.steps),
              static_cast<long long>(by_dynamics.steps));
}

TEST(Minimisation, CompressesAGasAtItsOwnCellStepNotTheDynamicsRateCap) {
  // The preparation's FIRE starts from the gas (docs/preparation.md): its cell moves by at
  // most FireParameters::cell_step of a contact's overlap under the target a step, however
  // low the dynamics' rate cap (here the preparation's at I = 1e-3), and so compresses the gas
  // in a given number of steps many times further than the dynamics at that cap.
  std::mt19937_64 rng(11);
  GasOptions gas;
  gas.n = 200;
  gas.material.friction = 0.0;
  const Packing start = granular_gas(gas, rng);
  const double pressure = 1e4, mean_diameter = 1.1e-3;
  EngineParameters parameters;
  parameters.reference_stress = pressure;
  parameters.max_strain_rate = 1e-3 / (mean_diameter * std::sqrt(start.material.density / pressure));
  Engine fire(start, parameters, CellControl::isotropic(pressure));
  fire.set_minimisation(true);
  Engine dynamics(start, parameters, CellControl::isotropic(pressure));
  const double overlap_strain = std::pow(pressure / start.material.effective_modulus(), 2.0 / 3.0);
  const int steps = 2000;
  double largest_step = 0.0, previous = 0.0;
  for (int k = 0; k < steps; ++k) {
    fire.step();
    largest_step = std::max(largest_step, std::abs(fire.strain()(0, 0) - previous));
    previous = fire.strain()(0, 0);
  }
  dynamics.run(steps);
  EXPECT_LE(largest_step, FireParameters::cell_step * overlap_strain * (1.0 + 1e-12));
  EXPECT_GT(largest_step, 0.99 * FireParameters::cell_step * overlap_strain) << "the cell ran at its cap";
  // Measured: 9.5 times (the dynamics' cell at its cap moves 6.6e-7 a step at the time step of
  // 0.2, 3e-7 at the former 0.1; FIRE's 6.4e-6, whatever the time step).
  EXPECT_GT(fire.strain()(0, 0), 5.0 * dynamics.strain()(0, 0))
      << "FIRE " << fire.strain()(0, 0) << ", the dynamics " << dynamics.strain()(0, 0);
  EXPECT_GT(fire.solid_fraction(), 0.36) << "the gas, at 0.35, was compressed";
  // Nor does a rate cap higher than FIRE's step lift it (a fast assembly's, here 1000 times the
  // one above: times FIRE's long steps, several of its strain steps; a 20-grain gas blew up so).
  parameters.max_strain_rate *= 1000.0;
  Engine fast(start, parameters, CellControl::isotropic(pressure));
  fast.set_minimisation(true);
  double fast_step = 0.0;
  previous = 0.0;
  for (int k = 0; k < steps; ++k) {
    fast.step();
    fast_step = std::max(fast_step, std::abs(fast.strain()(0, 0) - previous));
    previous = fast.strain()(0, 0);
  }
  EXPECT_LE(fast_step, FireParameters::cell_step * overlap_strain * (1.0 + 1e-12));
}

TEST(Minimisation, ResumedFromACheckpointEndsBitwise) {
  const std::int64_t total = 3000;
  EngineParameters parameters;
  parameters.skin_fraction = 1e-4;  // frequent rebuilds, so that one falls after step 300
  Engine uninterrupted(frictionless_crystal(), parameters, sheared_target());
  uninterrupted.set_minimisation(true);
  std::optional<Engine> resumed;
  testing::run_and_resume(uninterrupted, 300, total, "minimisation_checkpoint.h5", resumed);
  ASSERT_TRUE(resumed);
  ASSERT_TRUE(resumed->minimisation().active);
  EXPECT_EQ(resumed->minimisation().steps, uninterrupted.minimisation().steps);
  EXPECT_EQ(resumed->minimisation().alpha, uninterrupted.minimisation().alpha);
  EXPECT_EQ(resumed->minimisation().step_scale, uninterrupted.minimisation().step_scale);
  EXPECT_EQ(resumed->minimisation().downhill_steps, uninterrupted.minimisation().downhill_steps);
  EXPECT_EQ(resumed->time_step(), uninterrupted.time_step());
  testing::expect_identical(uninterrupted, *resumed);
}

}  // namespace
}  // namespace granet::dynamics
