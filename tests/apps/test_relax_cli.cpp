// `granet relax` and `granet probe` end to end: JSON keys, equilibrium reached and kept,
// packings from another code, resume from a checkpoint, and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <utility>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/core/rattlers.hpp"
#include "io_helpers.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

/// 108 grains with overlaps near those of a 100 kPa state.
std::string start_file(const std::string& name) {
  const std::string path = testing::scratch_path(name);
  write_plain_text(path, testing::perturbed_fcc(3, 1e-3, 1.5e-4, 0.001, 5e-5, 3));
  return path;
}

/// The pairs of the contacts whose normal force exceeds 1e-4 of the mean (the force
/// criterion's scale).
std::set<std::pair<std::size_t, std::size_t>> loaded_contacts(const Packing& p) {
  double mean = 0.0;
  for (const StoredContact& c : p.contacts) mean += c.normal_force / static_cast<double>(p.contacts.size());
  std::set<std::pair<std::size_t, std::size_t>> loaded;
  for (const StoredContact& c : p.contacts)
    if (c.normal_force > 1e-4 * mean) loaded.insert(std::minmax(c.i, c.j));
  return loaded;
}

/// The largest displacement from a to b of the grains that are not rattlers of `network`
/// (rattlers move freely and carry no force).
double largest_displacement(const Packing& a, const Packing& b, const Packing& network) {
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (const StoredContact& c : network.contacts) edges.emplace_back(c.i, c.j);
  const std::vector<bool> rattler = find_rattlers(network.n_grains(), edges);
  double largest = 0.0;
  for (std::size_t k = 0; k < a.n_grains(); ++k)
    if (!rattler[k]) largest = std::max(largest, a.cell.min_image(b.position[k] - a.position[k]).norm());
  return largest;
}

TEST(RelaxCli, ReachesThePressureAndReportsTheDocumentedKeys) {
  const std::string out = testing::scratch_path("relaxed-cli.h5");
  const CommandResult r = run(granet_command("relax --quiet --json --pressure 1e5 --out " + out + " " + start_file("relax-start.txt")));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"converged", "steps", "seconds", "phi", "z", "z_star", "P", "sigma", "force_imbalance",
                          "torque_imbalance"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_NEAR(j["P"].get<double>() / 1e5, 1.0, 1e-4);
  EXPECT_LT(j["force_imbalance"].get<double>(), 1e-4);
  // The stored state says which criteria it met, and `info` agrees about the balance.
  const PackingState state = read_granet_hdf5_state(out, -1);
  EXPECT_EQ(state.run_texts.at("equilibrium"), "met");
  EXPECT_EQ(state.run_numbers.at("equilibrium_force_met"), 1.0);
  const CommandResult info = run(granet_command("info --json " + out));
  ASSERT_EQ(info.exit_code, 0);
  EXPECT_LT(nlohmann::json::parse(info.out)["force_imbalance"].get<double>(), 1e-4);
}

TEST(RelaxCli, AnEquilibratedPackingStaysWhereItIs) {
  // Frictionless, so that a LAMMPS dump (which carries no tangential history) holds the state.
  const std::string first = testing::scratch_path("relaxed-mu0.h5");
  ASSERT_EQ(run(granet_command("relax --quiet --mu 0 --pressure 1e5 --force-tol 1e-6 --torque-tol 1e-6 --out " + first +
                               " " + start_file("relax-mu0.txt")))
                .exit_code,
            0);
  const Packing relaxed = read_granet_hdf5_state(first, -1).packing;
  const std::string dump = testing::scratch_path("relaxed-mu0.lammps");
  write_lammps_dump(dump, relaxed);
  for (const std::string& input : {first, dump}) {
    const std::string again = testing::scratch_path("relaxed-again.h5");
    const CommandResult r = run(granet_command("relax --quiet --json --mu 0 --pressure 1e5 --out " + again + " " + input));
    ASSERT_EQ(r.exit_code, 0) << input;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_LE(j["steps"].get<long>(), 200) << input;  // two checks, 200 steps apart
    // Within the motion its residual velocities allow (the kinetic criterion) and far below the
    // overlaps (~1.2e-7 m); the contact network is unchanged.
    // The dump holds the state rotated into LAMMPS's frame if its cell has tilted (the shear
    // stresses were relaxed, docs/dynamics.md): compare with the state as read from the input.
    const Packing before = read_packing(input).packing;
    const Packing after = read_granet_hdf5_state(again, -1).packing;
    EXPECT_LT(largest_displacement(before, after, relaxed), 1.2e-8) << input;
    // The contacts that carry force: one whose force is below the force criterion's 1e-4 of the
    // mean is, within the criteria, as good as open, and may close or open within that motion
    // (at the time step of 0.2 one of 397 closed, carrying 1.4e-5 of the mean).
    EXPECT_EQ(loaded_contacts(after), loaded_contacts(relaxed)) << input;
  }
}

TEST(RelaxCli, ResumedRunEndsBitwiseWhereTheUninterruptedRunEnds) {
  const std::string start = start_file("relax-resume.txt");
  const std::string whole = testing::scratch_path("relax-whole.h5");
  const std::string part = testing::scratch_path("relax-part.h5");
  const std::string checkpoint = testing::scratch_path("relax-part.checkpoint.h5");
  std::filesystem::remove(checkpoint);
  const std::string common = "relax --quiet --pressure 1e5 --skin 0.0005 ";  // frequent rebuilds
  ASSERT_EQ(run(granet_command(common + "--out " + whole + " " + start)).exit_code, 0);
  // A run stopped early (as if killed) that left a checkpoint behind, then resumed.
  const CommandResult stopped = run(granet_command(common + "--max-steps 3000 --checkpoint-every 1000 --checkpoint " +
                                                   checkpoint + " --out " + part + " " + start));
  EXPECT_EQ(stopped.exit_code, 5) << "not converged yet";
  ASSERT_TRUE(std::filesystem::exists(checkpoint));
  ASSERT_EQ(run(granet_command("relax --quiet --resume --checkpoint " + checkpoint + " --out " + part)).exit_code, 0);
  const PackingState a = read_granet_hdf5_state(whole, -1), b = read_granet_hdf5_state(part, -1);
  ASSERT_EQ(a.step, b.step);
  for (std::size_t k = 0; k < a.packing.n_grains(); ++k)
    for (int d = 0; d < 3; ++d) ASSERT_EQ(a.packing.position[k][d], b.packing.position[k][d]) << k;
}

TEST(RelaxCli, LocalDampingUnderItsNameAndItsFormerOne) {
  const std::string start = start_file("relax-damping.txt");
  for (const std::string option : {"--local-damping", "--global-damping"}) {
    const std::string out = testing::scratch_path("relax-damping.h5");
    const CommandResult r =
        run(granet_command("relax --quiet --pressure 1e5 --max-steps 10 " + option + " 0.25 --out " + out + " " + start));
    EXPECT_EQ(r.exit_code, 5) << option << ": " << r.out;  // stopped at the limit, state written
    EXPECT_EQ(read_granet_hdf5_state(out, -1).run_numbers.at("local_damping"), 0.25) << option;
  }
}

TEST(RelaxCli, BadRequestsAreClearErrors) {
  const std::string start = start_file("relax-bad.txt");
  const std::string out = testing::scratch_path("relax-bad.h5");
  CommandResult r = run(granet_command("relax --out " + out + " " + start), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--pressure"), std::string::npos) << r.out;
  r = run(granet_command("relax --pressure -5 --out " + out + " " + start), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("positive"), std::string::npos) << r.out;
  r = run(granet_command("relax --resume --checkpoint /nonexistent/cp.h5 --out " + out), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("no checkpoint"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(ProbeCli, ReportsTheDocumentedKeysAndAgreesWithModuli) {
  const std::string relaxed = testing::scratch_path("probe-relaxed.h5");
  ASSERT_EQ(run(granet_command("relax --quiet --pressure 1e5 --force-tol 1e-7 --torque-tol 1e-7 --out " + relaxed + " " +
                               start_file("probe-start.txt")))
                .exit_code,
            0);
  const CommandResult p = run(granet_command("probe --json --amplitude 1e-8 " + relaxed));
  ASSERT_EQ(p.exit_code, 0) << p.out;
  const auto probe = nlohmann::json::parse(p.out);
  for (const char* key : {"C", "amplitude", "sliding_contacts", "seconds"}) EXPECT_TRUE(probe.contains(key)) << key;
  const CommandResult m = run(granet_command("moduli --json " + relaxed));
  ASSERT_EQ(m.exit_code, 0);
  const auto moduli = nlohmann::json::parse(m.out);
  double scale = 0.0, difference = 0.0;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) {
      scale = std::max(scale, std::abs(moduli["C"][i][k].get<double>()));
      difference = std::max(difference, std::abs(moduli["C"][i][k].get<double>() - probe["C"][i][k].get<double>()));
    }
  // Assembled with friction: the unloading rescale of the stored tangential forces keeps the
  // two a few 1e-3 apart (docs/dynamics.md); well below that, they are the same tensor.
  EXPECT_LT(difference, 5e-3 * scale);
}

}  // namespace
}  // namespace granet
