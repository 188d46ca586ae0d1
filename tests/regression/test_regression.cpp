// Regression: small stored packings (made by `granet prepare`, tests/regression/packings/)
// and their stored results (references/): the moduli C, the lowest eigenvalues of the
// vibration problem and the floppy-mode counts, computed by the granet command on 1 and 2
// ranks and compared with stated tolerances. `regression_tests --regenerate` rewrites the
// references (tests/regression/regenerate.sh, for a change meant to change them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace granet::testing {
namespace {

using nlohmann::json;

struct RegressionCase {
  std::string name;     ///< packings/<name>.h5 and references/<name>.json
  std::string springs;  ///< options of modes and floppy ("--frictionless" for the frictionless packing)
};

const std::vector<RegressionCase> cases = {
    {"dhi_64_frictional", ""},
    {"dhi_64_frictionless", "--frictionless"},
    {"dlo_100_frictional", ""},
};

// The direct solve and the dense eigensolver are exact to round-off (about 1e-13 relative
// here); the tolerances leave room for other compilers and BLAS, not for changed physics.
constexpr double moduli_tolerance = 1e-9;      // x max |C_ref|, per entry
constexpr double eigenvalue_tolerance = 1e-9;  // x lambda_ref, per eigenvalue
constexpr int lowest_modes = 6;
const char* const floppy_counts[] = {"zero_modes", "translations", "mechanisms", "springless", "one_contact",
                                     "two_contact", "contacts", "hyperstaticity"};

std::string packing_path(const RegressionCase& c) {
  return std::string(GRANET_REGRESSION_DIR) + "/packings/" + c.name + ".h5";
}
std::string reference_path(const RegressionCase& c) {
  return std::string(GRANET_REGRESSION_DIR) + "/references/" + c.name + ".json";
}

json granet_json(int ranks, const std::string& arguments) {
  const std::string command = std::string(GRANET_MPIEXEC) + " -np " + std::to_string(ranks) + " --oversubscribe " +
                              granet_command(arguments + " --json");
  const CommandResult result = run(command);
  if (result.exit_code != 0) throw std::runtime_error(command + ": exit " + std::to_string(result.exit_code));
  return json::parse(result.out);
}

/// The three results of a packing, as stored in its reference file.
json compute(const RegressionCase& c, int ranks) {
  const std::string packing = packing_path(c);
  const json moduli = granet_json(ranks, "moduli " + packing);
  const json modes = granet_json(ranks, "modes " + packing + " " + c.springs + " --nev " + std::to_string(lowest_modes));
  const json floppy = granet_json(ranks, "floppy " + packing + " " + c.springs);
  json counts;
  for (const char* name : floppy_counts) counts[name] = floppy.at(name);
  std::vector<double> eigenvalues = modes.at("eigenvalue").get<std::vector<double>>();
  eigenvalues.resize(std::min<std::size_t>(eigenvalues.size(), lowest_modes));
  return {{"packing", "packings/" + c.name + ".h5"},
          {"C", moduli.at("C")},
          {"lowest_eigenvalues", eigenvalues},
          {"eigenvalue_problem", modes.at("problem")},
          {"floppy", counts}};
}

class Regression : public ::testing::TestWithParam<std::tuple<RegressionCase, int>> {};

TEST_P(Regression, MatchesItsStoredReference) {
  const auto& [c, ranks] = GetParam();
  std::ifstream in(reference_path(c));
  ASSERT_TRUE(in) << reference_path(c) << ": missing; run tests/regression/regenerate.sh";
  const json reference = json::parse(in);
  const json now = compute(c, ranks);

  const auto c_ref = reference.at("C").get<std::vector<std::vector<double>>>();
  const auto c_now = now.at("C").get<std::vector<std::vector<double>>>();
  double scale = 0.0;
  for (const auto& row : c_ref)
    for (double v : row) scale = std::max(scale, std::fabs(v));
  ASSERT_EQ(c_now.size(), 6u);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR(c_now[i][j], c_ref[i][j], moduli_tolerance * scale) << "C" << i + 1 << j + 1;

  const auto lambda_ref = reference.at("lowest_eigenvalues").get<std::vector<double>>();
  const auto lambda_now = now.at("lowest_eigenvalues").get<std::vector<double>>();
  ASSERT_EQ(lambda_now.size(), lambda_ref.size());
  ASSERT_EQ(lambda_ref.size(), static_cast<std::size_t>(lowest_modes));
  for (std::size_t k = 0; k < lambda_ref.size(); ++k)
    EXPECT_NEAR(lambda_now[k], lambda_ref[k], eigenvalue_tolerance * lambda_ref[k]) << "eigenvalue " << k;
  EXPECT_EQ(now.at("eigenvalue_problem"), reference.at("eigenvalue_problem"));

  for (const char* name : floppy_counts) EXPECT_EQ(now.at("floppy").at(name), reference.at("floppy").at(name)) << name;
}

std::string case_name(const ::testing::TestParamInfo<Regression::ParamType>& info) {
  return std::get<0>(info.param).name + "_np" + std::to_string(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(StoredPackings, Regression,
                         ::testing::Combine(::testing::ValuesIn(cases), ::testing::Values(1, 2)), case_name);

int regenerate() {
  for (const auto& c : cases) {
    json reference = compute(c, 1);
    reference["made_by"] = "tests/regression/regenerate.sh (granet moduli, modes --nev 6, floppy; one rank)";
    std::ofstream(reference_path(c)) << std::setw(2) << reference << '\n';
    std::printf("%s: written\n", reference_path(c).c_str());
  }
  return 0;
}

}  // namespace
}  // namespace granet::testing

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--regenerate") return granet::testing::regenerate();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
