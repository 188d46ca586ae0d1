// Blow-up detection: an unstable integration stops the run with a NumericalError naming the
// step and the grain; a stable one runs on.
#include <gtest/gtest.h>

#include <string>

#include "granet/core/error.hpp"
#include "granet/dynamics/engine.hpp"
#include "lattice_factory.hpp"

namespace granet::dynamics {
namespace {

/// 108 grains with overlaps near those of a 100 kPa state.
Packing start() { return testing::perturbed_fcc(3, 1e-3, 1.5e-4, 0.001, 5e-5, 3); }

/// The message of the blow-up within `steps`, or "" if none.
std::string blow_up_message(double normal_damping, int steps) {
  EngineParameters parameters;
  parameters.normal_damping = normal_damping;
  parameters.time_step_fraction = 0.5;  // the largest allowed
  Engine engine(start(), parameters, CellControl::fixed());
  try {
    engine.run(steps);
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

TEST(BlowUp, AnUnstableStepStopsNamingTheStepAndTheGrain) {
  // Explicit damping is stable while c dt / m* = 2 zeta f < 2; at zeta = 100, f = 0.5 each step
  // reverses the relative velocity and multiplies it by ~99.
  const std::string message = blow_up_message(100.0, 100);
  ASSERT_FALSE(message.empty());
  EXPECT_EQ(message.rfind("the DEM blew up at step ", 0), 0u) << message;
  EXPECT_NE(message.find(": grain "), std::string::npos) << message;
  EXPECT_NE(message.find(" in one step, more than its radius 0.0005 m"), std::string::npos) << message;
  EXPECT_NE(message.find("try a smaller --dt-fraction (now 0.5)"), std::string::npos) << message;
}

TEST(BlowUp, AStableStepRunsOn) { EXPECT_EQ(blow_up_message(0.5, 2000), ""); }

/// The message of one step (or "") with grain 4 moving `fraction` of its radius in that step.
std::string one_step_moving_grain_4(double fraction) {
  const Packing rest = Engine(start(), EngineParameters{}, CellControl::fixed()).packing();
  Engine probe(rest, EngineParameters{}, CellControl::fixed());
  Packing moving = rest;
  moving.velocity[4] = Eigen::Vector3d(0.6, 0.0, 0.8) * (fraction * 0.5 * moving.diameter[4] / probe.time_step());
  Engine engine(moving, EngineParameters{}, CellControl::fixed());
  try {
    engine.step();
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

TEST(BlowUp, TheRadiusTestStopsJustAboveTheRadius) {
  // Just above the radius stops, just below runs on (the first half kick changes the velocity
  // by ~1e-6 of itself).
  const std::string above = one_step_moving_grain_4(1.001);
  EXPECT_NE(above.find("grain " + std::to_string(start().id[4]) + " moved "), std::string::npos) << above;
  EXPECT_EQ(one_step_moving_grain_4(0.995), "");
  EXPECT_EQ(one_step_moving_grain_4(0.5), "");
}

TEST(BlowUp, AMinimisationTooFastForFiresSmallestStepStopsNamingTheGrain) {
  // While minimising no grain moves more than a tenth of the smallest radius a step (the step is
  // shortened), so the radius test above cannot fire; a grain that would need a step below
  // FIRE's smallest for that stops the run instead. Grain 1 is sent at 1e6 m/s along its force
  // (so the first step is downhill and FIRE keeps the velocity): a tenth of 0.5 mm takes 5e-11 s.
  Packing fast = Engine(start(), EngineParameters{}, CellControl::fixed()).packing();
  ASSERT_GT(fast.reported_force[0].norm(), 0.0);
  fast.velocity[0] = 1e6 * fast.reported_force[0].normalized();
  Engine engine(fast, EngineParameters{}, CellControl::fixed());
  engine.set_minimisation(true);
  try {
    engine.step();
    FAIL() << "the step was taken";
  } catch (const NumericalError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("the DEM blew up at step 1 while minimising: grain " + std::to_string(fast.id[0]) + " moves at ", 0), 0u)
        << message;
    EXPECT_NE(message.find("less than FIRE's smallest step"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace granet::dynamics
