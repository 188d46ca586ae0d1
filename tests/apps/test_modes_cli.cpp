// `granet modes` and `granet floppy` end to end: JSON keys and values, 1 and 2 ranks, the
// CSV and HDF5 outputs, and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "granet/solvers/mode_file.hpp"
#include "granet/core/packing_io.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

std::string written(const std::string& name, const Packing& p) {
  const std::string path = testing::scratch_path(name);
  write_plain_text(path, p);
  return path;
}

std::string mpi2(const std::string& arguments) {
  return std::string(GRANET_MPIEXEC) + " -np 2 --oversubscribe " + granet_command(arguments);
}

TEST(ModesCli, JsonOfASimpleCubicCrystal) {
  const CommandResult r = run(granet_command("modes --json --dos 6 " + written("sc.txt", testing::simple_cubic(3, 1e-3, 1e-3))));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"omega", "participation", "rotational_share", "zero_modes", "method", "dos", "kernel_complete"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["zero_modes"], 3);
  EXPECT_EQ(j["method"], "dense");
  ASSERT_EQ(j["omega"].size(), 6u * 27u - 3u);
  for (std::size_t k = 0; k < j["omega"].size(); ++k) {
    if (k > 0) {
      EXPECT_GE(j["omega"][k].get<double>(), j["omega"][k - 1].get<double>());
    }
    EXPECT_GT(j["participation"][k].get<double>(), 0.0);
    EXPECT_LE(j["participation"][k].get<double>(), 1.0 + 1e-12);
    EXPECT_GE(j["rotational_share"][k].get<double>(), -1e-15);
    EXPECT_LE(j["rotational_share"][k].get<double>(), 1.0 + 1e-15);
  }
  double counted = 0.0;
  for (const auto& c : j["dos"]["counts"]) counted += c.get<double>();
  EXPECT_EQ(counted, 159.0);
  EXPECT_EQ(j["dos"]["method"], "exact");
}

TEST(ModesCli, AnasaziOnTwoRanksAgreesWithTheDenseReference) {
  const std::string path = written("pfcc.txt", testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3));
  const CommandResult dense = run(granet_command("modes --json --method dense --nev 6 " + path));
  const CommandResult ks = run(mpi2("modes --json --method krylov-schur --nev 6 " + path));
  ASSERT_EQ(dense.exit_code, 0) << dense.out;
  ASSERT_EQ(ks.exit_code, 0) << ks.out;
  const nlohmann::json d = nlohmann::json::parse(dense.out), k = nlohmann::json::parse(ks.out);
  EXPECT_EQ(k["ranks"], 2);
  ASSERT_EQ(d["omega"].size(), 6u);
  ASSERT_EQ(k["omega"].size(), 6u);
  for (std::size_t m = 0; m < 6; ++m) EXPECT_NEAR(k["omega"][m].get<double>() / d["omega"][m].get<double>(), 1.0, 1e-8);
  EXPECT_EQ(k["zero_modes"], d["zero_modes"]);

  // Block Davidson with a block of 2 (not its default 4) finds the same modes.
  const CommandResult bd = run(granet_command("modes --json --method block-davidson --block-size 2 --nev 6 " + path));
  ASSERT_EQ(bd.exit_code, 0) << bd.out;
  const nlohmann::json b = nlohmann::json::parse(bd.out);
  ASSERT_EQ(b["omega"].size(), 6u);
  for (std::size_t m = 0; m < 6; ++m) EXPECT_NEAR(b["omega"][m].get<double>() / d["omega"][m].get<double>(), 1.0, 1e-8);
  EXPECT_NE(run(granet_command("modes --block-size 0 " + path)).exit_code, 0);

  // Without a factorization, on two ranks: the same modes, the preconditioner named.
  const CommandResult mg = run(mpi2("modes --json --method lobpcg-multigrid --nev 6 " + path));
  ASSERT_EQ(mg.exit_code, 0) << mg.out;
  const nlohmann::json g = nlohmann::json::parse(mg.out);
  EXPECT_EQ(g["method"], "lobpcg-multigrid");
  EXPECT_EQ(g["preconditioner"].get<std::string>().rfind("multigrid:", 0), 0u) << g["preconditioner"];
  EXPECT_EQ(g["shift_invert_solver"], "");
  EXPECT_GT(g["operator_applications"].get<long long>(), 0);
  ASSERT_EQ(g["omega"].size(), 6u);
  for (std::size_t m = 0; m < 6; ++m) EXPECT_NEAR(g["omega"][m].get<double>() / d["omega"][m].get<double>(), 1.0, 1e-8);
  EXPECT_EQ(g["zero_modes"], d["zero_modes"]);
}

TEST(ModesCli, WritesModesToCsvAndHdf5NormalisedByTheMass) {
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.04, 0.01, 2);
  const std::string path = written("pfcc2.txt", p), csv = testing::scratch_path("modes.csv"),
                    h5 = testing::scratch_path("modes.h5");
  const CommandResult r = run(granet_command("modes --json --nev 4 --csv " + csv + " --modes " + h5 + " " + path));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::ifstream in(csv);
  std::string line;
  int rows = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "mode,omega,eigenvalue,participation,rotational_share,residual");
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 4);
  const solvers::ModeFile modes = solvers::read_mode_file(h5);
  ASSERT_EQ(modes.n_modes(), 4u);
  ASSERT_EQ(modes.grain_id.size(), p.n_grains());
  EXPECT_EQ(modes.problem, "mass");
  for (std::size_t m = 0; m < 4; ++m) {
    EXPECT_DOUBLE_EQ(modes.omega[m], j["omega"][m].get<double>());
    double kinetic = 0.0;  // v^T M v
    for (std::size_t g = 0; g < p.n_grains(); ++g) {
      const double d = p.diameter[g], mass = p.material.density * M_PI * d * d * d / 6.0;
      for (int c = 0; c < 6; ++c) {
        const double v = modes.vectors[(m * p.n_grains() + g) * 6 + c];
        kinetic += (c < 3 ? mass : mass * d * d / 10.0) * v * v;
      }
    }
    EXPECT_NEAR(kinetic, 1.0, 1e-12);
  }
}

TEST(ModesCli, WindowAndStiffnessProblemAndBadInput) {
  // A disordered network: no degenerate frequencies for the Krylov search to split.
  const std::string path = written("pfcc-window.txt", testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3));
  const nlohmann::json all = nlohmann::json::parse(run(granet_command("modes --json " + path)).out);
  const double low = all["omega"][20].get<double>() * 0.999999, high = all["omega"][60].get<double>() * 1.000001;
  const CommandResult w = run(granet_command("modes --json --method krylov-schur --window " + std::to_string(low) + ":" +
                                             std::to_string(high) + " " + path));
  ASSERT_EQ(w.exit_code, 0) << w.out;
  const nlohmann::json jw = nlohmann::json::parse(w.out);
  std::size_t inside = 0;
  for (const auto& o : all["omega"]) inside += o.get<double>() >= low && o.get<double>() <= high;
  EXPECT_EQ(jw["omega"].size(), inside);
  const CommandResult s = run(granet_command("modes --json --stiffness " + path));
  ASSERT_EQ(s.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(s.out)["problem"], "stiffness");
  const CommandResult bad = run(granet_command("modes --window 3:x " + path), true);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("--window"), std::string::npos) << bad.out;
  EXPECT_NE(run(granet_command("modes --mass --stiffness " + path)).exit_code, 0);
  // A window needs a factorization: bad input (exit 2), naming the method.
  const CommandResult no_window = run(granet_command("modes --method lobpcg-multigrid --window 1:2 " + path), true);
  EXPECT_EQ(no_window.exit_code, 2) << no_window.out;
  EXPECT_NE(no_window.out.find("lobpcg-multigrid"), std::string::npos) << no_window.out;
  const CommandResult no_file = run(granet_command("modes --solver-params /nonexistent/mg.xml " + path), true);
  EXPECT_EQ(no_file.exit_code, 2) << no_file.out;
  EXPECT_NE(no_file.out.find("/nonexistent/mg.xml: no such file"), std::string::npos) << no_file.out;
}

TEST(FloppyCli, ChainReportOnOneAndTwoRanks) {
  const Packing chain = testing::chain(4, 1e-3, 1e-3);
  const std::string path = written("chain.txt", chain);
  for (const bool two : {false, true}) {
    const CommandResult r = run(two ? mpi2("floppy --json " + path) : granet_command("floppy --json " + path));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    for (const char* key : {"zero_modes", "translations", "springless", "one_contact", "two_contact", "mechanisms",
                            "hyperstaticity", "grains"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["zero_modes"], 13);
    EXPECT_EQ(j["translations"], 3);
    EXPECT_EQ(j["two_contact"], 4);
    EXPECT_EQ(j["mechanisms"], 6);
    EXPECT_EQ(j["hyperstaticity"], 1);
    ASSERT_EQ(j["grains"]["mechanisms"].size(), 1u);
    EXPECT_EQ(j["grains"]["mechanisms"][0]["grains"], nlohmann::json({1, 2, 3, 4}));
    EXPECT_EQ(j["grains"]["two_contact"], nlohmann::json({1, 2, 3, 4}));
  }
}

TEST(FloppyCli, RattlerAndOneContactGrainsByKind) {
  Packing p = testing::simple_cubic(3, 1e-3, 1e-3);
  p.diameter[13] = 0.5e-3;  // a rattler in the middle
  const CommandResult backbone = run(granet_command("floppy --json " + written("sc-rattler.txt", p)));
  ASSERT_EQ(backbone.exit_code, 0) << backbone.out;
  const nlohmann::json b = nlohmann::json::parse(backbone.out);
  EXPECT_EQ(b["springless"], 1);
  EXPECT_EQ(b["grains"]["springless"], nlohmann::json({14}));  // ids start at 1
  EXPECT_EQ(b["zero_modes"], 9);
  const CommandResult dimer = run(granet_command("floppy --json --springs all " +
                                                 written("dimer.txt", testing::pair(1e-3, 1e-3, Eigen::Vector3d(0, 1, 1)))));
  ASSERT_EQ(dimer.exit_code, 0) << dimer.out;
  const nlohmann::json d = nlohmann::json::parse(dimer.out);
  EXPECT_EQ(d["one_contact"], 2);
  EXPECT_EQ(d["zero_modes"], 9);
  EXPECT_EQ(d["modes_by_kind"]["one_contact"], 6);
}

}  // namespace
}  // namespace granet
