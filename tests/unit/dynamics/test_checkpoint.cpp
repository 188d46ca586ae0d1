// Determinism and checkpoints: the same input gives the same trajectory bit for bit, and a
// run resumed from a checkpoint file ends where the uninterrupted run ends.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/checkpoint.hpp"
#include "granet/dynamics/engine.hpp"
#include "checkpointed_run.hpp"
#include "lattice_factory.hpp"

namespace granet::dynamics {
namespace {

Packing start() {
  Packing p = testing::perturbed_fcc(3, 1e-3, 6e-4, 0.003, 2e-4, 11);
  p.velocity[5] = Eigen::Vector3d(0.01, -0.02, 0.0);  // some motion, so that history matters
  return p;
}

/// 6000 steps with friction, a checkpoint written at the first neighbour rebuild after step
/// 2000, and a run resumed from it: it ends bitwise where the uninterrupted one ends, with the
/// checkpoint's friction and thread count (`threads` as asked, `expected_threads` as resolved).
void expect_resumed_run_ends_bitwise(unsigned threads, const std::string& file, unsigned expected_threads) {
  const std::int64_t total = 6000;
  EngineParameters parameters;
  parameters.skin_fraction = 0.002;  // frequent rebuilds, so that one falls after step 2000
  parameters.threads = threads;
  Engine uninterrupted(start(), parameters, CellControl::isotropic(1e6));
  uninterrupted.set_friction(0.4);
  std::optional<Engine> resumed;
  testing::run_and_resume(uninterrupted, 2000, total, file, resumed);
  ASSERT_TRUE(resumed);
  EXPECT_EQ(resumed->friction(), 0.4);
  EXPECT_EQ(resumed->n_threads(), expected_threads) << "the thread count comes from the checkpoint";
  testing::expect_identical(uninterrupted, *resumed);
}

TEST(Determinism, SameInputSameTrajectoryBitForBit) {
  Engine a(start(), EngineParameters{}, CellControl::isotropic(1e6));
  Engine b(start(), EngineParameters{}, CellControl::isotropic(1e6));
  a.run(3000);
  b.run(3000);
  testing::expect_identical(a, b);
}

TEST(Determinism, TwoRunsWithTwoThreadsAreBitwiseIdentical) {
  // Also 3 threads on this 2-core machine: the slices' sums do not depend on which thread
  // runs which slice, nor on whether a helper thread was scheduled at all.
  for (unsigned threads : {2u, 3u}) {
    EngineParameters parameters;
    parameters.threads = threads;
    parameters.local_damping = 0.1;  // the damping runs per grain block in the threaded loop
    Engine a(start(), parameters, CellControl::isotropic(1e6));
    Engine b(start(), parameters, CellControl::isotropic(1e6));
    ASSERT_EQ(a.n_threads(), threads);
    a.run(3000);
    b.run(3000);
    testing::expect_identical(a, b);
  }
}

TEST(Determinism, OneAndTwoThreadsDifferOnlyInRoundOffAtFirst) {
  // The slices are added in another order than the serial loop's: the forces differ in their
  // last bits, and after a few steps the positions by round-off only (the trajectories diverge
  // later, chaotically; docs/dynamics.md).
  EngineParameters one, two;
  two.threads = 2;
  Engine a(start(), one, CellControl::isotropic(1e6));
  Engine b(start(), two, CellControl::isotropic(1e6));
  EXPECT_EQ(a.n_threads(), 1u);
  a.run(50);
  b.run(50);
  const Packing pa = a.packing(), pb = b.packing();
  const double size = a.cell_matrix().norm();
  for (std::size_t k = 0; k < pa.n_grains(); ++k)
    ASSERT_LE((pa.position[k] - pb.position[k]).norm(), 1e-12 * size) << "grain " << k;
  EXPECT_NEAR(a.stress().trace(), b.stress().trace(), 1e-10 * std::abs(a.stress().trace()));
}

TEST(Determinism, TheAutomaticThreadCountIsOne) {
  // Since 24 December 2026 (2 from 4000 grains before: docs/benchmarks.md, why not).
  EngineParameters automatic;
  EXPECT_EQ(automatic.resolved_threads(3999), 1u);
  EXPECT_EQ(automatic.resolved_threads(4000), 1u);
  EXPECT_EQ(automatic.resolved_threads(1000000), 1u);
  automatic.threads = 3;
  EXPECT_EQ(automatic.resolved_threads(10), 3u);
  EngineParameters too_many;
  too_many.threads = 1000;
  EXPECT_THROW(too_many.validate(), InputError);
}

TEST(Checkpoint, ResumedRunWithTwoThreadsEndsBitwise) {
  expect_resumed_run_ends_bitwise(2, "checkpoint-threads.h5", 2u);
}

TEST(Checkpoint, StatesRecordTheThreadCountAndAFormerAutomaticOneResumesAsItRan) {
  // A state records the count the run used (1 for "automatic"); a checkpoint that recorded 0,
  // written when 0 meant 2 threads from 4000 grains on, resumes on that count (and so bitwise,
  // as ResumedRunWithTwoThreadsEndsBitwise shows for two threads).
  const Packing p = testing::perturbed_fcc(10, 1e-3, 6e-4, 0.003, 2e-4, 11);  // 4000 grains
  ASSERT_EQ(p.n_grains(), 4000u);
  EngineParameters parameters;
  parameters.skin_fraction = 0.002;
  Engine automatic(p, parameters, CellControl::isotropic(1e6));
  std::optional<PackingState> checkpoint;
  automatic.set_rebuild_hook([&](const Engine& e) {
    if (!checkpoint) checkpoint = e.state();
  });
  while (!checkpoint) automatic.step();
  const double recorded = checkpoint->run_integers.count("threads")
                              ? static_cast<double>(checkpoint->run_integers.at("threads"))
                              : checkpoint->run_numbers.at("threads");
  EXPECT_EQ(recorded, 1.0) << "the count as run, not 0 for automatic";
  EXPECT_EQ(Engine::resume(*checkpoint).n_threads(), 1u) << "automatic is one thread";
  PackingState former = *checkpoint;  // 0 where the record keeps the count
  if (former.run_integers.count("threads"))
    former.run_integers["threads"] = 0;
  else
    former.run_numbers["threads"] = 0.0;
  EXPECT_EQ(Engine::resume(former).n_threads(), 2u) << "0 meant 2 threads from 4000 grains";
}

TEST(Checkpoint, ACopiedEngineRunsOnItsOwnThreads) {
  EngineParameters parameters;
  parameters.threads = 2;
  Engine a(start(), parameters, CellControl::isotropic(1e6));
  a.run(100);
  Engine b = a;  // the copy starts its own helper thread
  a.run(500);
  b.run(500);
  testing::expect_identical(a, b);
}

TEST(Checkpoint, ResumedRunEndsBitwiseWhereTheUninterruptedRunEnds) {
  expect_resumed_run_ends_bitwise(0, "checkpoint.h5", 1u);  // 108 grains: one thread
}

TEST(Checkpoint, AResumedRelaxationStopsBitwiseWhereTheUninterruptedOneStops) {
  // 108 grains with overlaps near those of a 100 kPa state; frequent rebuilds.
  const Packing p = testing::perturbed_fcc(3, 1e-3, 1.5e-4, 0.001, 5e-5, 3);
  EngineParameters parameters;
  parameters.skin_fraction = 0.0005;
  const RelaxationOptions options;
  Engine whole(p, parameters, CellControl::isotropic(1e5));
  ASSERT_TRUE(relax(whole, options).converged);
  ASSERT_GT(whole.step_count(), 3000);

  // Stopped after 3000 steps (as if killed), with checkpoints every 1000 steps.
  const std::string path = testing::scratch_path("relax-checkpoint.h5");
  std::filesystem::remove(path);
  {
    Engine part(p, parameters, CellControl::isotropic(1e5));
    RelaxationOptions limited = options;
    limited.max_steps = 3000;
    RelaxationProgress progress;
    Checkpointer checkpointer({path, 1000, 0.0}, relaxation_records(limited, progress));
    checkpointer.attach(part);
    ASSERT_FALSE(relax(part, limited, {}, &progress).converged);
    EXPECT_GE(checkpointer.written(), 2u);
  }
  ResumedRelaxation resumed = resume_relaxation(path, options);
  EXPECT_EQ(resumed.options.max_steps, options.max_steps) << "the limit is the resuming caller's";
  EXPECT_LT(resumed.engine.step_count(), 3000);
  EXPECT_TRUE(relax(resumed.engine, resumed.options, {}, &resumed.progress).converged);
  testing::expect_identical(whole, resumed.engine);
}

TEST(Checkpoint, ByTimeEveryRebuildOnceTheTimeHasPassed) {
  EngineParameters parameters;
  parameters.skin_fraction = 0.002;
  Engine e(start(), parameters, CellControl::isotropic(1e6));
  Checkpointer checkpointer({testing::scratch_path("timed-checkpoint.h5"), 0, 1e-12});
  checkpointer.attach(e);
  const std::size_t before = e.n_neighbour_rebuilds();
  e.run(2000);
  ASSERT_GT(e.n_neighbour_rebuilds(), before);
  EXPECT_EQ(checkpointer.written(), e.n_neighbour_rebuilds() - before);
}

TEST(Checkpoint, NoCheckpointFileIsAClearError) {
  try {
    resume_relaxation("/nonexistent/cp.h5", RelaxationOptions{});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/cp.h5: no checkpoint to resume from");
  }
}

TEST(Checkpoint, RefusesAStateThatIsNotACheckpoint) {
  Engine e(start(), EngineParameters{}, CellControl::fixed());
  EXPECT_THROW(Engine::resume(e.state()), InputError);
}

}  // namespace
}  // namespace granet::dynamics
