// `granet info` end to end: JSON values on hand-built packings, errors and exit codes,
// and one JSON object from rank 0 under mpiexec -np 2.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "granet/core/packing_io.hpp"
#include "cli_runner.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

nlohmann::json info_json(const std::string& path, const std::string& extra = "") {
  const CommandResult r = run(granet_command("info --json " + extra + " " + path));
  EXPECT_EQ(r.exit_code, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

TEST(InfoCli, JsonOfSimpleCubicHasTheExactValues) {
  const Packing p = testing::simple_cubic(4, 1e-3, 1e-3);
  const std::string path = testing::scratch_path("sc.txt");
  write_plain_text(path, p);
  const nlohmann::json j = info_json(path);
  for (const char* key : {"N", "Nc", "z", "z_star", "x0", "phi", "sigma", "P", "K0", "K0_normal_forces",
                          "K0_first_order", "kappa", "fabric", "c2", "f2", "force_imbalance", "torque_imbalance"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["N"], 64);
  EXPECT_EQ(j["Nc"], 192);
  EXPECT_DOUBLE_EQ(j["z"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(j["z_star"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(j["x0"].get<double>(), 0.0);
  const double a = 1e-3 * (1 - 1e-3);
  EXPECT_NEAR(j["phi"].get<double>(), M_PI / 6 * std::pow(1e-3 / a, 3), 1e-12);
  const double e_tilde = 70e9 / 0.91;
  const double force = e_tilde * std::sqrt(1e-3) / 3 * std::pow(1e-6, 1.5);
  EXPECT_NEAR(j["P"].get<double>(), force / (a * a), 1e-9 * force / (a * a));
  EXPECT_NEAR(j["sigma"][1][1].get<double>(), force / (a * a), 1e-9 * force / (a * a));
  EXPECT_NEAR(j["sigma"][0][1].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(j["K0"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["K0_normal_forces"].get<double>(), 1.0, 1e-12);  // no tangential force: K0's own
  EXPECT_NEAR(j["K0_first_order"].get<double>(), 1.0, 1e-11);     // c2 = f2 = 0
  EXPECT_NEAR(j["c2"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["f2"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["fabric"][2][2].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_LT(j["force_imbalance"].get<double>(), 1e-10);
}

TEST(InfoCli, MaterialOptionsOverrideTheDefaults) {
  const std::string path = testing::scratch_path("sc-soft.txt");
  write_plain_text(path, testing::simple_cubic(3, 1e-3, 1e-3));
  const double glass = info_json(path)["P"].get<double>();
  const nlohmann::json soft = info_json(path, "--E 7e9 --nu 0.3");
  EXPECT_NEAR(soft["P"].get<double>(), glass / 10.0, 1e-12 * glass);
  EXPECT_EQ(soft["material"]["E"].get<double>(), 7e9);
}

TEST(InfoCli, PairReportsUndefinedQuantitiesAsNull) {
  const std::string path = testing::scratch_path("pair.dump");
  write_lammps_dump(path, testing::pair(1e-3, 1e-3, Eigen::Vector3d::UnitZ()));
  const nlohmann::json j = info_json(path);
  EXPECT_EQ(j["Nc"], 0);
  EXPECT_DOUBLE_EQ(j["x0"].get<double>(), 1.0);
  EXPECT_TRUE(j["z_star"].is_null());
  EXPECT_TRUE(j["c2"].is_null());
  EXPECT_GT(j["sigma"][2][2].get<double>(), 0.0);
  EXPECT_EQ(j["format"], "lammps");
}

TEST(InfoCli, TableIsPrintedByDefault) {
  const CommandResult r = run(granet_command(std::string("info ") + GRANET_EXAMPLE_PACKING));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("coordination z"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("solid fraction"), std::string::npos);
}

TEST(InfoCli, BadInputExitsNonZeroWithFileLineAndField) {
  const std::string path = testing::scratch_path("bad.txt");
  {
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("5 5 5\n1 1 1 1 1\n2 1 x 1 1\n", f);
    std::fclose(f);
  }
  const CommandResult r = run(granet_command("info " + path), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find(path + ":3: y"), std::string::npos) << r.out;
  const CommandResult missing = run(granet_command("info /nonexistent/packing.txt"), true);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.out.find("no such file"), std::string::npos) << missing.out;
  const CommandResult usage = run(granet_command("info"), true);
  EXPECT_NE(usage.exit_code, 0);
}

TEST(InfoCli, TwoRanksPrintOneObjectWithTheSameValues) {
  const std::string one = run(granet_command(std::string("info --json ") + GRANET_EXAMPLE_PACKING)).out;
  const CommandResult two = run(std::string(GRANET_MPIEXEC) + " -np 2 --oversubscribe " + granet_command(std::string("info --json ") + GRANET_EXAMPLE_PACKING));
  ASSERT_EQ(two.exit_code, 0) << two.out;
  const nlohmann::json a = nlohmann::json::parse(one);
  const nlohmann::json b = nlohmann::json::parse(two.out);  // throws if two objects were printed
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace granet
