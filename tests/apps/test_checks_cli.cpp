// The physical checks of info, moduli, modes and floppy: they fire on packings the moduli mean
// nothing for (diameters read as radii, 10 % overlaps, an unrelaxed packing, a state its file
// marks "not met"), stay silent on equilibrated ones, and --strict makes them exit 2.
// Coincident grains are bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "granet/core/packing_io.hpp"
#include "cli_runner.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

std::vector<std::string> failed_checks(const std::string& command) {
  const CommandResult r = run(granet_command(command));
  EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  return j["checks"]["failed"].get<std::vector<std::string>>();
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(ChecksCli, SilentOnEquilibratedPackings) {
  const std::string lattice = testing::scratch_path("checks-sc.txt");
  write_plain_text(lattice, testing::simple_cubic(4, 1e-3, 1e-3));
  EXPECT_TRUE(failed_checks("info --json " + lattice).empty());
  // A DEM-equilibrated disordered packing, through relax.
  const std::string start = testing::scratch_path("checks-fcc.txt"), relaxed = testing::scratch_path("checks-relaxed.h5");
  write_plain_text(start, testing::perturbed_fcc(3, 1e-3, 1.5e-4, 1e-3, 1e-3, 3));
  ASSERT_EQ(run(granet_command("relax " + start + " --pressure 1e5 --quiet --out " + relaxed)).exit_code, 0);
  for (const char* command : {"info --json ", "moduli --json ", "floppy --json "})
    EXPECT_TRUE(failed_checks(command + relaxed).empty()) << command;
  const CommandResult r = run(granet_command("moduli --strict " + relaxed), true);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("physical checks: all passed"), std::string::npos) << r.out;
  // The same frictional state as plain text, without its tangential forces: the force check is
  // the Coulomb bound (passed), the torque check is not measured, and nothing fails.
  const std::string text = testing::scratch_path("checks-relaxed.txt");
  write_plain_text(text, read_packing(relaxed).packing);
  const CommandResult plain = run(granet_command("info --json --strict " + text));
  ASSERT_EQ(plain.exit_code, 0) << plain.out;
  const nlohmann::json checks = nlohmann::json::parse(plain.out)["checks"];
  EXPECT_TRUE(checks["failed"].empty()) << checks.dump();
  for (const auto& check : checks["list"])
    if (check["name"] == "torque_imbalance") {
      EXPECT_FALSE(check["measured"].get<bool>());
    }
}

TEST(ChecksCli, DiametersReadAsRadiiAreFlagged) {
  // A dump whose radius column holds the diameters: every diameter read is twice the true one.
  Packing p = testing::simple_cubic(6, 1e-3, 1e-3);
  for (double& d : p.diameter) d *= 2.0;
  const std::string path = testing::scratch_path("checks-doubled.dump");
  write_lammps_dump(path, p);
  const auto failed = failed_checks("info --json " + path);
  EXPECT_TRUE(contains(failed, "solid_fraction"));
  EXPECT_TRUE(contains(failed, "max_overlap"));
  const CommandResult r = run(granet_command("moduli " + path), true);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("radius column holding diameters"), std::string::npos) << r.out;
  EXPECT_EQ(run(granet_command("moduli --strict " + path)).exit_code, 2);
  // With fewer cells the doubled diameters no longer fit the cell: bad input, with the hint.
  Packing small = testing::simple_cubic(3, 1e-3, 1e-3);
  for (double& d : small.diameter) d *= 2.0;
  write_lammps_dump(path, small);
  const CommandResult narrow = run(granet_command("info " + path), true);
  EXPECT_EQ(narrow.exit_code, 2);
  EXPECT_NE(narrow.out.find(path), std::string::npos) << narrow.out;
  EXPECT_NE(narrow.out.find("does the radius column hold diameters?"), std::string::npos) << narrow.out;
}

TEST(ChecksCli, TenPercentOverlapsAreFlagged) {
  const std::string path = testing::scratch_path("checks-overlap.txt");
  write_plain_text(path, testing::simple_cubic(4, 1e-3, 0.1));
  const auto failed = failed_checks("moduli --json " + path);
  EXPECT_TRUE(contains(failed, "max_overlap"));
  EXPECT_TRUE(contains(failed, "mean_overlap"));
  EXPECT_FALSE(contains(failed, "solid_fraction"));  // 0.718: dense, but possible
  const CommandResult r = run(granet_command("modes --strict --nev 3 " + path), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("Hertz's law is meant for overlaps of a few percent"), std::string::npos) << r.out;
}

TEST(ChecksCli, UnrelaxedPackingIsFlagged) {
  const auto failed = failed_checks("moduli --json " + std::string(GRANET_EXAMPLE_PACKING));
  EXPECT_TRUE(contains(failed, "force_imbalance"));
  const CommandResult r = run(granet_command("moduli " + std::string(GRANET_EXAMPLE_PACKING)), true);
  EXPECT_NE(r.out.find("relax it first"), std::string::npos) << r.out;
}

TEST(ChecksCli, StateMarkedNotMetIsFlagged) {
  const std::string start = testing::scratch_path("checks-start.txt"), out = testing::scratch_path("checks-notmet.h5");
  write_plain_text(start, testing::perturbed_fcc(3, 1e-3, 1.5e-4, 1e-3, 1e-3, 4));
  ASSERT_EQ(run(granet_command("relax " + start + " --pressure 1e5 --max-steps 400 --quiet --out " + out)).exit_code, 5);
  const auto failed = failed_checks("info --json " + out);
  EXPECT_TRUE(contains(failed, "stored_equilibrium"));
  const CommandResult r = run(granet_command("info " + out), true);
  EXPECT_NE(r.out.find("not met"), std::string::npos) << r.out;
  EXPECT_EQ(run(granet_command("info --strict " + out)).exit_code, 2);
}

TEST(ChecksCli, CoincidentGrainsAreBadInputNamingThem) {
  const std::string path = testing::scratch_path("checks-coincident.txt");
  {
    std::ofstream f(path);
    f << "0.01 0.01 0.01\n";
    f << "1 0.002 0.002 0.002 0.001\n";
    f << "2 0.004 0.002 0.002 0.001\n";
    f << "7 0.002 0.002 0.002 0.001\n";
  }
  const CommandResult r = run(granet_command("moduli " + path), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("grains id 1 and id 7 coincide"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(path), std::string::npos) << r.out;
}

}  // namespace
}  // namespace granet

namespace granet {
namespace {

TEST(ReportsCli, SayWhatProducedThem) {
  const std::string text = testing::scratch_path("source-sc.txt");
  write_plain_text(text, testing::simple_cubic(4, 1e-3, 1e-3));
  CommandResult r = run(granet_command("moduli --json --E 5e9 " + text));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["source"]["file"], text);
  EXPECT_EQ(j["source"]["format"], "text");
  EXPECT_EQ(j["source"]["material"]["E"]["source"], "option");
  EXPECT_EQ(j["source"]["material"]["E"]["value"].get<double>(), 5e9);
  EXPECT_EQ(j["source"]["material"]["nu"]["source"], "default");
  EXPECT_FALSE(j["source"]["granet_version"].get<std::string>().empty());
  EXPECT_EQ(j["contact_law"]["name"], "hertz");
  EXPECT_EQ(j["contact_law"]["solver"], "direct");
  // A relaxation cut short: its report says which criteria were not met, and its state carries
  // its material, read back as coming from the file.
  const std::string start = testing::scratch_path("source-start.txt"), out = testing::scratch_path("source-cut.h5");
  write_plain_text(start, testing::perturbed_fcc(3, 1e-3, 1.5e-4, 1e-3, 1e-3, 4));
  r = run(granet_command("relax " + start + " --pressure 1e5 --max-steps 400 --quiet --out " + out));
  EXPECT_EQ(r.exit_code, 5);
  EXPECT_NE(r.out.find("NOT met: limit"), std::string::npos) << r.out;
  r = run(granet_command("floppy --json " + out));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["source"]["material"]["mu"]["source"], "file");
  EXPECT_EQ(j["source"]["format"], "granet");
  EXPECT_EQ(j["settings"]["springs"], "backbone");
}

}  // namespace
}  // namespace granet
