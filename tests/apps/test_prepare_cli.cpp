// `granet prepare`, `granet compress` and the --all-states tables end to end.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "granet/core/packing_io.hpp"
#include "io_helpers.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

TEST(PrepareCli, MakesAStateAndTheCompressionPathTabulates) {
  const std::string state = testing::scratch_path("prepared-lli.h5");
  const CommandResult p = run(granet_command("prepare --quiet --json --state LLi --n 80 --seed 4 --inertia 3e-2 --out " + state));
  ASSERT_EQ(p.exit_code, 0) << p.out;
  const auto made = nlohmann::json::parse(p.out);
  for (const char* key : {"state", "converged", "phi", "z", "z_star", "x0", "K0", "c2", "f2", "stages", "seconds"})
    EXPECT_TRUE(made.contains(key)) << key;
  EXPECT_TRUE(made["converged"].get<bool>());
  EXPECT_EQ(read_granet_hdf5_state(state, -1).run_texts.at("protocol"), "LLi");

  const std::string path = testing::scratch_path("path-lli.h5");
  const CommandResult c = run(granet_command("compress --quiet --json " + state + " --sigma1 1e4,4e4 --unload --out " + path));
  ASSERT_EQ(c.exit_code, 0) << c.out;
  const auto cycle = nlohmann::json::parse(c.out);
  ASSERT_EQ(cycle["states"].size(), 4u);  // the starting state, then the three levels
  EXPECT_EQ(cycle["states"][0]["branch"], "start");
  for (const auto& row : cycle["states"]) {
    EXPECT_EQ(row["eps22"].get<double>(), 0.0);
    EXPECT_EQ(row["eps33"].get<double>(), 0.0);
    EXPECT_TRUE(row["converged"].get<bool>());
  }
  EXPECT_EQ(count_granet_hdf5_states(path), 4u);
  EXPECT_EQ(read_granet_hdf5_state(path, 0).label, "start");

  const CommandResult table = run(granet_command("info --all-states " + path));
  ASSERT_EQ(table.exit_code, 0);
  std::istringstream lines(table.out);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("index,label,sigma11", 0), 0u) << header;
  const auto fields = [](const std::string& row) {
    std::size_t commas = 0;
    bool quoted = false;
    for (char c : row) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) ++commas;
    }
    return commas + 1;
  };
  EXPECT_NE(header.find(",K0_normal_forces,K0_first_order"), std::string::npos) << header;
  int rows = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(fields(line), fields(header)) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  const CommandResult moduli = run(granet_command("moduli --all-states --json " + path));
  ASSERT_EQ(moduli.exit_code, 0);
  const auto all = nlohmann::json::parse(moduli.out);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_GT(all[2]["moduli"]["C11"].get<double>(), all[1]["moduli"]["C11"].get<double>()) << "stiffer under load";
}

TEST(PrepareCli, BadRequestsAreClearErrors) {
  const std::string out = testing::scratch_path("bad-prepare.h5");
  CommandResult r = run(granet_command("prepare --state XYi --n 50 --out " + out), true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find("XYi"), std::string::npos) << r.out;
  r = run(granet_command("compress " + std::string(GRANET_EXAMPLE_PACKING) + " --decades 4-7 --out " + out), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--decades"), std::string::npos) << r.out;
  r = run(granet_command("info --all-states " + std::string(GRANET_EXAMPLE_PACKING)), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("granet HDF5"), std::string::npos) << r.out;
  // A protocol's own options with another state: refused, not ignored.
  r = run(granet_command("prepare --state DHi --n 50 --axial-dilation --out " + out), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--axial-dilation applies to DLo only, not DHi"), std::string::npos) << r.out;
  r = run(granet_command("prepare --state LLo --n 50 --dilation 0.01 --out " + out), true);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("--dilation applies to the DL states"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace granet

namespace granet {
namespace {

TEST(HelpCli, ListsEveryCommandAndOnlyGranetsOptions) {
  const CommandResult r = testing::run(testing::granet_command("--help"));
  EXPECT_EQ(r.exit_code, 0);
  for (const char* command : {"info", "moduli", "relax", "probe", "prepare", "compress"})
    EXPECT_NE(r.out.find(command), std::string::npos) << command;
  EXPECT_EQ(r.out.find("kokkos"), std::string::npos) << "Kokkos must not answer granet's --help";
}

}  // namespace
}  // namespace granet
