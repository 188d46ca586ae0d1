// `granet moduli` end to end: the JSON keys and values on an FCC crystal with a closed form,
// 1 and 2 ranks, the iterative solver, matrix export, and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "granet/core/hertz_mindlin.hpp"
#include "granet/core/packing_io.hpp"
#include "io_helpers.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

std::string fcc_file() {
  const std::string path = testing::scratch_path("fcc-moduli.txt");
  write_plain_text(path, testing::face_centred_cubic(3, 1e-3, 1e-3));
  return path;
}

TEST(ModuliCli, JsonHasTheDocumentedKeysAndTheFccValues) {
  const CommandResult r = run(granet_command("moduli --json " + fcc_file()));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"C", "C_voigt", "moduli", "ti_deviation", "B", "B_voigt", "E1", "E2", "nu12", "nu23", "S_P",
                          "S_P_reuss", "velocities", "symmetry_error", "state", "solver"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"C11", "C22", "C12", "C23", "C44", "C55"}) EXPECT_TRUE(j["moduli"].contains(key)) << key;
  for (const char* key : {"VP1", "VP2", "VS1", "VS2"}) EXPECT_TRUE(j["velocities"].contains(key)) << key;
  for (const char* key : {"name", "ranks", "residual", "seconds"}) EXPECT_TRUE(j["solver"].contains(key)) << key;
  EXPECT_EQ(j["state"]["N"], 108);
  const HertzMindlinLaw law{Material{}};
  const double kn = law.normal_stiffness(1e-3, 1e-6), kt = law.tangential_stiffness(kn);
  const double a = std::sqrt(2.0) * 0.999e-3;
  EXPECT_NEAR(j["moduli"]["C11"].get<double>(), 2 * (kn + kt) / a, 1e-9 * (kn + kt) / a);
  EXPECT_NEAR(j["moduli"]["C12"].get<double>(), (kn - kt) / a, 1e-9 * (kn + kt) / a);
  EXPECT_NEAR(j["moduli"]["C55"].get<double>(), (kn + kt) / a, 1e-9 * (kn + kt) / a);
  EXPECT_NEAR(j["C"][3][3].get<double>(), (kn + kt) / a, 1e-9 * (kn + kt) / a);
  EXPECT_EQ(j["solver"]["ranks"], 1);
  EXPECT_LT(j["solver"]["residual"].get<double>(), 1e-10);
  // The process's peak resident set: more than 5 MB (the libraries alone map more: 100 MB
  // measured), less than 1 GB for 108 grains; one rank holds it all.
  const double peak = j["memory"]["peak_bytes_largest_rank"].get<double>();
  EXPECT_GT(peak, 5e6);
  EXPECT_LT(peak, 1e9);
  EXPECT_EQ(j["memory"]["peak_bytes_all_ranks"].get<double>(), peak);
  EXPECT_DOUBLE_EQ(j["memory"]["peak_bytes_per_grain"].get<double>(), peak / 108.0);
  // Cubic, not transversely isotropic: C44 - (C22 - C23)/2 = (K_N - K_T)/(2a), and the
  // deviation reports it relative to max |C| = C11.
  EXPECT_NEAR(j["ti_deviation"].get<double>(), (kn - kt) / (4 * (kn + kt)), 1e-9);
  // Isotropic stress: S_P = 1/B.
  EXPECT_NEAR(j["S_P"].get<double>() * j["B"].get<double>(), 1.0, 1e-9);
}

TEST(ModuliCli, TwoRanksAndIterativeSolverGiveTheSameTensor) {
  const std::string path = std::string(GRANET_EXAMPLE_PACKING);
  const nlohmann::json one = nlohmann::json::parse(run(granet_command("moduli --json " + path)).out);
  const CommandResult two = run(std::string(GRANET_MPIEXEC) + " -np 2 --oversubscribe " + granet_command("moduli --json " + path));
  ASSERT_EQ(two.exit_code, 0) << two.out;
  const nlohmann::json b = nlohmann::json::parse(two.out);
  const nlohmann::json cg = nlohmann::json::parse(run(granet_command("moduli --json --solver iterative " + path)).out);
  EXPECT_EQ(b["solver"]["ranks"], 2);
  // Two processes' peaks: their sum exceeds the larger one.
  EXPECT_GT(b["memory"]["peak_bytes_all_ranks"].get<double>(), b["memory"]["peak_bytes_largest_rank"].get<double>());
  const double scale = one["C"][0][0].get<double>();
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(b["C"][i][k].get<double>(), one["C"][i][k].get<double>(), 1e-10 * scale);
      EXPECT_NEAR(cg["C"][i][k].get<double>(), one["C"][i][k].get<double>(), 1e-8 * scale);
    }
  // On two ranks each holds the contacts of its own grains: the state's summary and checks are
  // the one rank's, to round-off.
  std::size_t compared = 0;
  for (const auto& [key, value] : one["state"].items()) {
    if (!value.is_number()) continue;
    ASSERT_TRUE(b["state"].contains(key)) << key;
    const double x = value.get<double>(), y = b["state"][key].get<double>();
    EXPECT_NEAR(y, x, 1e-10 * std::max(1.0, std::abs(x))) << key;
    ++compared;
  }
  EXPECT_GT(compared, 10u);
  EXPECT_EQ(b["checks"]["passed"], one["checks"]["passed"]);
}

TEST(ModuliCli, ExportsMatrixMarketFiles) {
  const std::string dir = testing::scratch_path("export");
  const CommandResult r = run(granet_command("moduli --export-matrices " + dir + " " + fcc_file()));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* name : {"G.mtx", "Kloc.mtx", "K.mtx", "dofs.txt"}) EXPECT_TRUE(std::filesystem::exists(dir + "/" + name)) << name;
  // Dimensions line of K: (6N+6) square, N = 108.
  std::ifstream k(dir + "/K.mtx");
  std::string line;
  while (std::getline(k, line) && line[0] == '%') {
  }
  long rows = 0, columns = 0;
  std::istringstream(line) >> rows >> columns;
  EXPECT_EQ(rows, 654);
  EXPECT_EQ(columns, 654);
}

TEST(ModuliCli, BadParametersAreClearErrors) {
  const std::string xml = testing::text_file("bad.xml", "<ParameterList><Parameter name=\"Solver\" type=\"string\"");
  const CommandResult r = run(granet_command("moduli --solver-params " + xml + " " + fcc_file()), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("bad.xml"), std::string::npos) << r.out;
  const std::string pair = testing::scratch_path("pair.txt");
  write_plain_text(pair, testing::pair(1e-3, 1e-3, Eigen::Vector3d::UnitX()));
  const CommandResult none = run(granet_command("moduli " + pair), true);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.out.find("no force-carrying contacts"), std::string::npos) << none.out;
}

}  // namespace
}  // namespace granet
