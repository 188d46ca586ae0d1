// `granet prepare` and `granet compress` killed with SIGKILL mid-run and rerun with --resume
// end with output files whose every state is bit for bit the uninterrupted run's.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "cli_runner.hpp"
#include "granet/core/packing_io.hpp"
#include "io_helpers.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

void expect_same_series(const std::string& a_path, const std::string& b_path) {
  const std::vector<PackingState> a = read_granet_hdf5(a_path), b = read_granet_hdf5(b_path);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t s = 0; s < a.size(); ++s) {
    const PackingState &x = a[s], &y = b[s];
    ASSERT_EQ(x.step, y.step) << "state " << s;
    ASSERT_EQ(x.packing.n_grains(), y.packing.n_grains());
    for (std::size_t k = 0; k < x.packing.n_grains(); ++k)
      for (int d = 0; d < 3; ++d) {
        ASSERT_EQ(x.packing.position[k][d], y.packing.position[k][d]) << "state " << s << ", grain " << k;
        ASSERT_EQ(x.packing.velocity[k][d], y.packing.velocity[k][d]) << "state " << s << ", grain " << k;
      }
    EXPECT_EQ(x.packing.cell.h(), y.packing.cell.h()) << "state " << s;
    ASSERT_EQ(x.packing.contacts.size(), y.packing.contacts.size()) << "state " << s;
    for (std::size_t c = 0; c < x.packing.contacts.size(); ++c)
      ASSERT_EQ(x.packing.contacts[c].tangential_force, y.packing.contacts[c].tangential_force) << "state " << s;
    // The run/ records, but the source (the file names differ).
    EXPECT_EQ(x.run_numbers, y.run_numbers) << "state " << s;
    auto texts_x = x.run_texts, texts_y = y.run_texts;
    texts_x.erase("source");
    texts_y.erase("source");
    EXPECT_EQ(texts_x, texts_y) << "state " << s;
  }
}

/// Starts `command` in the background, kills it with SIGKILL once `checkpoint` exists, and
/// returns whether it was still running then.
bool kill_after_first_checkpoint(const std::string& command, const std::string& checkpoint) {
  const CommandResult started = run("sh -c '" + command + " > /dev/null 2>&1 & echo $!'");
  const pid_t pid = std::stoi(started.out);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!std::filesystem::exists(checkpoint) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const bool running = ::kill(pid, 0) == 0;
  ::kill(pid, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  return running;
}

const std::string prepare_options = "prepare --quiet --state DLo --n 60 --seed 4 --inertia 3e-2 ";

/// The outputs of an uninterrupted run (`whole`) and of one to kill and resume (`part`, with its
/// default checkpoint file), the latter two removed.
struct Outputs {
  std::string whole, part, checkpoint;
  explicit Outputs(const std::string& name)
      : whole(testing::scratch_path(name + "-whole.h5")),
        part(testing::scratch_path(name + "-part.h5")),
        checkpoint(part + ".checkpoint.h5") {
    std::filesystem::remove(part);
    std::filesystem::remove(checkpoint);
  }
};

TEST(CheckpointsCli, PrepareKilledAndResumedEndsBitwiseAsUninterrupted) {
  const Outputs out("prepare");
  const std::string &whole = out.whole, &part = out.part, &checkpoint = out.checkpoint;
  const CommandResult uninterrupted = run(granet_command(prepare_options + "--out " + whole));
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.out;
  ASSERT_TRUE(kill_after_first_checkpoint(granet_command(prepare_options + "--checkpoint-every 3000 --out " + part),
                                          checkpoint))
      << "the run ended before its first checkpoint";
  ASSERT_TRUE(std::filesystem::exists(checkpoint));
  ASSERT_FALSE(std::filesystem::exists(part)) << "killed before the end, it wrote no state";
  const CommandResult resumed = run(granet_command(prepare_options + "--checkpoint-every 3000 --resume --out " + part));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
  expect_same_series(whole, part);

  // Resumed with other options: refused (exit 2), naming the option.
  const CommandResult other = run(
      granet_command("prepare --quiet --state DLo --n 60 --seed 5 --inertia 3e-2 --resume --checkpoint " + checkpoint +
                     " --out " + testing::scratch_path("prepare-other.h5")),
      true);
  EXPECT_EQ(other.exit_code, 2) << other.out;
  EXPECT_NE(other.out.find("run/prepare_seed_low"), std::string::npos) << other.out;
}

TEST(CheckpointsCli, CompressKilledAndResumedEndsBitwiseAsUninterrupted) {
  const std::string start = testing::scratch_path("compress-start.h5");
  ASSERT_EQ(run(granet_command("prepare --quiet --state LLo --n 60 --seed 2 --inertia 3e-2 --out " + start)).exit_code, 0);
  const std::string path_options =
      "compress --quiet --sigma1 1e4,3e5,1e6 --unload --inertia 3e-2 --stabilization 2000 " + start + " ";
  const Outputs out("compress");
  const std::string &whole = out.whole, &part = out.part, &checkpoint = out.checkpoint;
  const CommandResult uninterrupted = run(granet_command(path_options + "--out " + whole));
  ASSERT_EQ(uninterrupted.exit_code, 0) << uninterrupted.out;
  // Checkpoints only from the third level on (by steps since the start), so that the kill falls
  // after some states were stored.
  ASSERT_TRUE(kill_after_first_checkpoint(granet_command(path_options + "--checkpoint-every 40000 --out " + part),
                                          checkpoint))
      << "the path ended before its first checkpoint";
  const std::size_t left = count_granet_hdf5_states(part);
  ASSERT_GE(left, 2u) << "the kill fell before a level was stored";
  ASSERT_LT(left, count_granet_hdf5_states(whole)) << "the kill fell after the last level";
  const CommandResult resumed = run(granet_command(path_options + "--checkpoint-every 40000 --resume --out " + part));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out;
  expect_same_series(whole, part);
}

}  // namespace
}  // namespace granet
