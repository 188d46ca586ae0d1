// One definition of each equilibrium measure: the DEM's report on its own state and the
// summary `granet info` makes of the same state, read back as a packing, agree.
#include <gtest/gtest.h>

#include "granet/dynamics/engine.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

TEST(EquilibriumMeasures, EngineAndInfoAgreeOnTheSameState) {
  Packing start = testing::perturbed_fcc(3, 1e-3, 1.5e-4, 1e-3, 1e-3, 7);
  start.material.friction = 0.3;
  dynamics::Engine engine(start, dynamics::EngineParameters{}, dynamics::CellControl::isotropic(1e5));
  engine.run(1500);  // mid-way: grains moving, forces out of balance, tangential springs loaded
  const dynamics::EquilibriumReport report = engine.equilibrium(dynamics::EquilibriumCriteria{});
  const Packing state = engine.packing();
  const network::StateSummary summary = network::summarize(state, network::build_contact_network(state));
  ASSERT_GT(report.contacts, 100u);
  EXPECT_GT(report.force_imbalance, 1e-3);  // far from balance: the comparison means something
  EXPECT_GT(report.kinetic_ratio, 1e-6);
  EXPECT_NEAR(summary.force_imbalance, report.force_imbalance, 1e-10 * report.force_imbalance);
  EXPECT_NEAR(summary.torque_imbalance, report.torque_imbalance, 1e-10 * report.torque_imbalance);
  EXPECT_NEAR(summary.kinetic_ratio, report.kinetic_ratio, 1e-10 * report.kinetic_ratio);
}

}  // namespace
}  // namespace granet
