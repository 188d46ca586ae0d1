// Determinism and checkpoints: the same input gives the same trajectory bit for bit, and a
// run resumed from a checkpoint file ends where the uninterrupted run ends.
#include <gtest/gtest.h>

#include <optional>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/engine.hpp"
#include "lattice_factory.hpp"

namespace granet::dynamics {
namespace {

Packing start() {
  Packing p = testing::perturbed_fcc(3, 1e-3, 6e-4, 0.003, 2e-4, 11);
  p.velocity[5] = Eigen::Vector3d(0.01, -0.02, 0.0);  // some motion, so that history matters
  return p;
}

void expect_identical(const Engine& a, const Engine& b) {
  ASSERT_EQ(a.step_count(), b.step_count());
  EXPECT_EQ(a.time(), b.time());
  const Packing pa = a.packing(), pb = b.packing();
  for (std::size_t k = 0; k < pa.n_grains(); ++k) {
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(pa.position[k][d], pb.position[k][d]) << "grain " << k;
      ASSERT_EQ(pa.velocity[k][d], pb.velocity[k][d]) << "grain " << k;
      ASSERT_EQ(pa.angular_velocity[k][d], pb.angular_velocity[k][d]) << "grain " << k;
    }
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(a.cell_matrix()(r, c), b.cell_matrix()(r, c));
  ASSERT_EQ(pa.contacts.size(), pb.contacts.size());
  for (std::size_t c = 0; c < pa.contacts.size(); ++c)
    for (int d = 0; d < 3; ++d) ASSERT_EQ(pa.contacts[c].tangential_force[d], pb.contacts[c].tangential_force[d]);
}

TEST(Determinism, SameInputSameTrajectoryBitForBit) {
  Engine a(start(), EngineParameters{}, CellControl::isotropic(1e6));
  Engine b(start(), EngineParameters{}, CellControl::isotropic(1e6));
  a.run(3000);
  b.run(3000);
  expect_identical(a, b);
}

TEST(Checkpoint, ResumedRunEndsBitwiseWhereTheUninterruptedRunEnds) {
  const std::int64_t total = 6000;
  EngineParameters parameters;
  parameters.skin_fraction = 0.002;  // frequent rebuilds, so that one falls after step 2000
  Engine uninterrupted(start(), parameters, CellControl::isotropic(1e6));
  uninterrupted.set_friction(0.4);
  const std::string path = testing::scratch_path("checkpoint.h5");
  std::int64_t checkpoint_step = -1;
  uninterrupted.set_rebuild_hook([&](const Engine& e) {
    if (checkpoint_step < 0 && e.step_count() >= 2000) {
      write_granet_hdf5(path, std::vector<PackingState>{e.state()});
      checkpoint_step = e.step_count();
    }
  });
  uninterrupted.run(total);
  ASSERT_GE(checkpoint_step, 2000) << "no neighbour rebuild after step 2000";
  ASSERT_LT(checkpoint_step, total);

  Engine resumed = Engine::resume(read_granet_hdf5_state(path, 0));
  EXPECT_EQ(resumed.friction(), 0.4);
  resumed.run(total - resumed.step_count());
  expect_identical(uninterrupted, resumed);
}

TEST(Checkpoint, RefusesAStateThatIsNotACheckpoint) {
  Engine e(start(), EngineParameters{}, CellControl::fixed());
  EXPECT_THROW(Engine::resume(e.state()), InputError);
}

}  // namespace
}  // namespace granet::dynamics
