// `granet replicate` and the multigrid solver end to end: a replicated equilibrated packing has
// exactly its cell's moduli, so 2x2x2 copies of a small DHi (frictionless-assembled, z* ~ 6)
// and LLi (frictional, z* ~ 4.6) state, solved by block CG with rigid-body MueLu on 1 and 2
// ranks, must give the C that CHOLMOD gives for the cell.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "granet/core/packing_io.hpp"
#include "io_helpers.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

struct Prepared {
  std::string cell, replica;
  double z_star = 0.0;
};

/// A small state of `protocol`, made once per test binary, and its 2x2x2 replica.
const Prepared& prepared(const std::string& protocol) {
  static std::map<std::string, Prepared> made;
  auto found = made.find(protocol);
  if (found != made.end()) return found->second;
  Prepared p;
  p.cell = testing::scratch_path("replicate-" + protocol + ".h5");
  p.replica = testing::scratch_path("replicate-" + protocol + "-2x2x2.h5");
  const CommandResult r = run(granet_command("prepare --quiet --json --state " + protocol +
                                             " --n 80 --seed 5 --inertia 3e-2 --out " + p.cell));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  p.z_star = j["z_star"].get<double>();
  const CommandResult rep = run(granet_command("replicate " + p.cell + " --times 2 2 2 --out " + p.replica));
  EXPECT_EQ(rep.exit_code, 0) << rep.out;
  return made.emplace(protocol, p).first->second;
}

nlohmann::json moduli(const std::string& path, const std::string& solver, int ranks = 1) {
  const std::string command = granet_command("moduli --json --solver " + solver + " " + path);
  const CommandResult r =
      run(ranks == 1 ? command : std::string(GRANET_MPIEXEC) + " -np " + std::to_string(ranks) + " --oversubscribe " + command);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

double max_abs(const nlohmann::json& c) {
  double m = 0.0;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) m = std::max(m, std::abs(c[i][k].get<double>()));
  return m;
}

void expect_cell_moduli(const std::string& protocol, double z_low, double z_high) {
  const Prepared& p = prepared(protocol);
  EXPECT_GT(p.z_star, z_low);
  EXPECT_LT(p.z_star, z_high);
  EXPECT_EQ(read_granet_hdf5_state(p.replica).packing.n_grains(), 8u * read_granet_hdf5_state(p.cell).packing.n_grains());
  const nlohmann::json cell = moduli(p.cell, "direct");
  const double scale = max_abs(cell["C"]);
  nlohmann::json one_rank;
  for (int ranks : {1, 2}) {
    const nlohmann::json big = moduli(p.replica, "multigrid", ranks);
    // On two ranks each reads its own grains (network/grain_part.hpp): the same state as one.
    if (ranks == 1) one_rank = big;
    for (const char* field : {"N", "Nc", "n_rattlers", "n_geometric_contacts", "n_stale_stored_contacts"})
      EXPECT_EQ(big["state"][field], one_rank["state"][field]) << field << " on " << ranks << " ranks";
    for (const char* field : {"phi", "z_star", "K0", "f2", "force_imbalance", "torque_imbalance", "kinetic_ratio"})
      EXPECT_NEAR(big["state"][field].get<double>(), one_rank["state"][field].get<double>(),
                  1e-12 * std::abs(one_rank["state"][field].get<double>()))
          << field << " on " << ranks << " ranks";
    EXPECT_EQ(big["solver"]["ranks"], ranks);
    EXPECT_EQ(big["solver"]["choice"], "multigrid");
    EXPECT_EQ(big["solver"]["name"].get<std::string>().rfind("multigrid:Block CG+muelu", 0), 0u) << big["solver"]["name"];
    EXPECT_LT(big["solver"]["residual"].get<double>(), 1e-9);
    EXPECT_GT(big["solver"]["iterations"].get<int>(), 0);
    EXPECT_EQ(big["n_backbone_grains"].get<std::size_t>(), 8 * cell["n_backbone_grains"].get<std::size_t>());
    for (int i = 0; i < 6; ++i)
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(big["C"][i][k].get<double>(), cell["C"][i][k].get<double>(), 1e-8 * scale)
            << protocol << " on " << ranks << " ranks, C" << i + 1 << k + 1;
  }
}

TEST(ReplicateCli, FrictionlessAssembledReplicaHasTheCellsModuli) { expect_cell_moduli("DHi", 5.5, 6.5); }

TEST(ReplicateCli, FrictionalReplicaHasTheCellsModuli) { expect_cell_moduli("LLi", 4.0, 5.2); }

TEST(ReplicateCli, ABadGrainInTheLastRanksRowsFailsEveryRankNamingIt) {
  // Two ranks read the replica's grains in halves: the bad row is rank 1's alone.
  Packing p = read_granet_hdf5_state(prepared("DHi").replica).packing;
  const std::size_t bad = p.n_grains() - 3;
  p.diameter[bad] = 0.0;
  const std::string path = testing::scratch_path("replicate-bad-row.h5");
  write_granet_hdf5(path, p);
  const CommandResult r = run(std::string(GRANET_MPIEXEC) + " -np 2 --oversubscribe " +
                                  granet_command("moduli --solver multigrid " + path),
                              true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(path + ": /states/000000/grains/diameter: entry " + std::to_string(bad) + " is not positive"),
            std::string::npos)
      << r.out;
}

TEST(ReplicateCli, AutoChoosesCholmodForASmallNetworkAndSaysWhy) {
  const nlohmann::json j = moduli(prepared("LLi").cell, "auto");
  EXPECT_EQ(j["solver"]["choice"], "direct");
  EXPECT_NE(j["solver"]["reason"].get<std::string>().find("CHOLMOD"), std::string::npos) << j["solver"]["reason"];
  EXPECT_EQ(j["solver"]["name"], "direct:cholmod");
}

TEST(ReplicateCli, BadCountsAreInputErrors) {
  const std::string out = testing::scratch_path("bad-replica.h5");
  EXPECT_EQ(run(granet_command("replicate " + prepared("LLi").cell + " --times 2 0 2 --out " + out)).exit_code, 2);
  EXPECT_NE(run(granet_command("replicate " + prepared("LLi").cell + " --times 2 2 --out " + out)).exit_code, 0);
}

}  // namespace
}  // namespace granet
