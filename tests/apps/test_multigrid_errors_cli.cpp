// The multigrid path's failures as a user meets them (docs/errors.md): its parameters are
// checked like the others', a parameter MueLu or Belos rejects is bad input, and a solve that
// does not converge is a numerical error; on 2 ranks each is one status and one message.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_runner.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

/// A stored frictional packing of 100 grains with two-coordinated grains (tests/regression).
const std::string kPacking = std::string(GRANET_REGRESSION_DIR) + "/packings/dlo_100_frictional.h5";

std::size_t count(const std::string& text, const std::string& fragment) {
  std::size_t n = 0;
  for (auto at = text.find(fragment); at != std::string::npos; at = text.find(fragment, at + 1)) ++n;
  return n;
}

/// `granet moduli --solver multigrid` with a parameter file whose body is `xml`, on `ranks`.
CommandResult multigrid_with(const std::string& name, const std::string& xml, int ranks) {
  const std::string file = testing::scratch_path(name + ".xml");
  std::ofstream(file) << "<ParameterList>\n  <ParameterList name=\"Multigrid\">\n" << xml << "  </ParameterList>\n</ParameterList>\n";
  const std::string command = granet_command("moduli --json --solver multigrid --solver-params " + file + " " + kPacking);
  return run(ranks == 1 ? "timeout 120 " + command
                        : "timeout 120 " + std::string(GRANET_MPIEXEC) + " -np 2 --oversubscribe " + command,
             true);
}

struct Case {
  std::string name, xml;
  int status;
  std::string message;
};

TEST(MultigridErrorsCli, EachFailureIsOneMessageWithItsStatusOnOneAndTwoRanks) {
  const std::vector<Case> cases = {
      {"key", "    <Parameter name=\"Belos Solvr\" type=\"string\" value=\"Block CG\"/>\n", 2,
       "granet: error: " + testing::scratch_path("key.xml") +
           ": solver parameters: unknown key 'Belos Solvr' in 'Multigrid' (valid keys: 'Belos Solver', 'Block Scaling', 'Belos', 'MueLu')"},
      {"muelu",
       "    <ParameterList name=\"MueLu\">\n      <Parameter name=\"smoother: tpye\" type=\"string\" "
       "value=\"CHEBYSHEV\"/>\n    </ParameterList>\n",
       2,
       "granet: error: solver parameters: Multigrid (MueLu set-up): The parameter name \"smoother: tpye\" is not valid. "
       "Did you mean \"smoother: type\"?"},
      {"belos", "    <Parameter name=\"Belos Solver\" type=\"string\" value=\"Blok CG\"/>\n", 2,
       "granet: error: solver parameters: Multigrid (Belos Blok CG): "},
      {"iterations",
       "    <ParameterList name=\"Belos\">\n      <Parameter name=\"Maximum Iterations\" type=\"int\" value=\"2\"/>\n"
       "    </ParameterList>\n",
       4, "> 1e-09 after 2 iterations; the result is not trusted"},
  };
  for (const Case& c : cases)
    for (int ranks : {1, 2}) {
      const CommandResult r = multigrid_with(c.name, c.xml, ranks);
      EXPECT_EQ(r.exit_code, c.status) << c.name << " on " << ranks << ":\n" << r.out;
      EXPECT_EQ(count(r.out, c.message), 1u) << c.name << " on " << ranks << ":\n" << r.out;
      EXPECT_EQ(count(r.out, "granet: "), 1u) << c.name << " on " << ranks << ":\n" << r.out;
      // MueLu's list of every valid name with its distance to the misspelled one stays unprinted.
      EXPECT_EQ(count(r.out, "| "), 0u) << c.name << " on " << ranks << ":\n" << r.out;
    }
}

}  // namespace
}  // namespace granet
