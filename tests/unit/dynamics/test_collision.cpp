// Two spheres colliding head-on: the Hertz solution without damping, the restitution of the
// damping law with it.
#include <gtest/gtest.h>

#include <cmath>

#include "granet/dynamics/engine.hpp"

namespace granet::dynamics {
namespace {

constexpr double kD = 1e-3;      // diameter [m]
constexpr double kSpeed = 0.1;   // approach speed [m/s]

Packing approaching_pair() {
  Packing p;
  p.cell = Cell::orthogonal(10 * kD, 10 * kD, 10 * kD);
  const double gap = 1e-6;
  p.add_grain(1, Eigen::Vector3d(5 * kD - 0.5 * (kD + gap), 5 * kD, 5 * kD), kD);
  p.add_grain(2, Eigen::Vector3d(5 * kD + 0.5 * (kD + gap), 5 * kD, 5 * kD), kD);
  p.velocity[0] = Eigen::Vector3d(0.5 * kSpeed, 0, 0);
  p.velocity[1] = Eigen::Vector3d(-0.5 * kSpeed, 0, 0);
  return p;
}

struct Collision {
  double duration = 0.0;
  double rebound_speed = 0.0;
};

Collision collide(double damping) {
  EngineParameters parameters;
  parameters.normal_damping = damping;
  parameters.time_step_fraction = 0.01;
  parameters.reference_stress = 1e8;  // a fixed step, much finer than the collision needs
  Engine engine(approaching_pair(), parameters, CellControl::fixed());
  Collision c;
  double start = -1.0;
  for (int k = 0; k < 200000; ++k) {
    engine.step();
    const bool touching = engine.n_contacts() > 0;
    if (touching && start < 0.0) start = engine.time() - 0.5 * engine.time_step();
    if (!touching && start >= 0.0) {
      c.duration = engine.time() - 0.5 * engine.time_step() - start;
      break;
    }
  }
  const Packing p = engine.packing();
  c.rebound_speed = (p.velocity[0] - p.velocity[1]).norm();
  return c;
}

TEST(HertzCollision, DurationAndReboundMatchTheHertzSolution) {
  const Material glass;
  const double reduced_mass = 0.5 * 2500.0 * std::acos(-1.0) / 6.0 * kD * kD * kD;
  const double reduced_radius = kD / 4.0;                       // R1 R2 / (R1 + R2)
  const double contact_modulus = 0.5 * glass.effective_modulus();  // E* for two equal solids
  const double expected = 2.868 * std::pow(reduced_mass * reduced_mass /
                                               (reduced_radius * contact_modulus * contact_modulus * kSpeed), 0.2);
  const Collision c = collide(0.0);
  EXPECT_NEAR(c.duration / expected, 1.0, 2e-3) << "t_c = " << c.duration << " s, Hertz " << expected;
  // Elastic: kinetic energy before and after agree.
  EXPECT_NEAR(c.rebound_speed * c.rebound_speed / (kSpeed * kSpeed), 1.0, 1e-6);
}

/// The overlap equation of the damping law, m* h'' = -(F_el(h) + c(h) h'), F >= 0, integrated
/// independently with classical Runge-Kutta at a tiny step: returns the restitution coefficient.
double restitution_of_the_law(double zeta) {
  const Material glass;
  const double e_tilde = glass.effective_modulus(), d = kD;
  const double m = 0.5 * 2500.0 * std::acos(-1.0) / 6.0 * kD * kD * kD;
  auto acceleration = [&](double h, double rate) {
    if (h <= 0.0) return 0.0;
    const double kn = 0.5 * e_tilde * std::sqrt(d * h);
    const double force = std::max(0.0, e_tilde * std::sqrt(d * h) * h / 3.0 + zeta * 2.0 * std::sqrt(m * kn) * rate);
    return -force / m;
  };
  double h = 0.0, rate = kSpeed;
  const double dt = 1e-10;
  for (int k = 0; k < 10000000; ++k) {
    const double k1h = rate, k1v = acceleration(h, rate);
    const double k2h = rate + 0.5 * dt * k1v, k2v = acceleration(h + 0.5 * dt * k1h, rate + 0.5 * dt * k1v);
    const double k3h = rate + 0.5 * dt * k2v, k3v = acceleration(h + 0.5 * dt * k2h, rate + 0.5 * dt * k2v);
    const double k4h = rate + dt * k3v, k4v = acceleration(h + dt * k3h, rate + dt * k3v);
    h += dt / 6.0 * (k1h + 2 * k2h + 2 * k3h + k4h);
    rate += dt / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (h <= 0.0 && rate < 0.0) break;
  }
  return -rate / kSpeed;
}

TEST(HertzCollision, RestitutionIsTheOneOfTheDampingLaw) {
  for (double zeta : {0.1, 0.5}) {
    const double expected = restitution_of_the_law(zeta);
    const double measured = collide(zeta).rebound_speed / kSpeed;
    EXPECT_NEAR(measured, expected, 2e-3) << "zeta = " << zeta;
    EXPECT_LT(measured, 0.99);
  }
}

}  // namespace
}  // namespace granet::dynamics
