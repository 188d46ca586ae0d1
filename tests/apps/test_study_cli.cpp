// `granet study` end to end on a tiny study (two states, two levels, loading and unloading):
// its table and its results/ equal `granet moduli` and `granet info` of the same stored states,
// and a study killed mid-run and rerun recomputes nothing it had stored and ends with the same
// table.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_runner.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/core/state_results.hpp"
#include "granet/solvers/elastic_analysis.hpp"
#include "io_helpers.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

// N = 60 and fast assembly (I = 3e-2) keep each run within seconds; the physics is not the
// point here, the bookkeeping is.
const std::string tiny_study =
    "study --no-plots --quiet --states DHi,LLo --n 60 --sigma1 1e4,1e5 --preparation-inertia 3e-2 "
    "--path-inertia 3e-2 --stabilization 500 --jobs 2 --out ";
constexpr std::size_t states_per_series = 3;  // 1e4, 1e5 loading, 1e4 unloading

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The CSV as rows of named fields.
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::map<std::string, std::string> row;
    std::size_t k = 0;
    for (std::string field; std::getline(fields, field, ',');) row[header.at(k++)] = field;
    EXPECT_EQ(k, header.size()) << line;
    rows.push_back(row);
  }
  return rows;
}

class StudyCli : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    directory_ = testing::scratch_path("study");
    std::filesystem::remove_all(directory_);
    result_ = run(granet_command(tiny_study + directory_), true);
  }
  static std::string directory_;
  static CommandResult result_;
};
std::string StudyCli::directory_;
CommandResult StudyCli::result_;

/// CSV fields carry 10 significant digits.
void expect_field(const std::map<std::string, std::string>& row, const std::string& name, double expected) {
  const double value = std::stod(row.at(name));
  EXPECT_NEAR(value, expected, 1e-9 * std::abs(expected) + 1e-300) << name << " of " << row.at("state") << " "
                                                                   << row.at("law") << " " << row.at("index");
}

TEST_F(StudyCli, TableAndResultsEqualModuliAndInfoOfTheStoredStates) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  EXPECT_NE(result_.out.find("states: 0 found stored, 6 made; moduli: 0 states found with their results, 6 computed"),
            std::string::npos)
      << result_.out;
  const auto rows = read_csv(directory_ + "/study.csv");
  ASSERT_EQ(rows.size(), 2u * 2u * states_per_series);  // states x laws x path
  for (const std::string state : {"DHi", "LLo"}) {
    const std::string file = directory_ + "/" + state + "_s1.h5";
    ASSERT_EQ(count_granet_hdf5_states(file), states_per_series);
    const CommandResult info = run(granet_command("info --all-states --json " + file));
    ASSERT_EQ(info.exit_code, 0);
    const auto infos = nlohmann::json::parse(info.out);
    for (const std::string law : {"hertz", "linear"}) {
      const CommandResult moduli = run(granet_command("moduli --all-states --json --law " + law + " " + file));
      ASSERT_EQ(moduli.exit_code, 0);
      const auto all = nlohmann::json::parse(moduli.out);
      ASSERT_EQ(all.size(), states_per_series);
      for (std::size_t k = 0; k < states_per_series; ++k) {
        const auto row = std::find_if(rows.begin(), rows.end(), [&](const auto& r) {
          return r.at("state") == state && r.at("law") == law && r.at("index") == std::to_string(k);
        });
        ASSERT_NE(row, rows.end()) << state << " " << law << " " << k;
        EXPECT_EQ(row->at("branch"), k == 2 ? "unloading" : "loading");
        EXPECT_EQ(row->at("samples"), "1");
        EXPECT_EQ(row->at("C11_sd"), "nan") << "no spread from one sample";
        const auto& m = all[k];
        for (const char* key : {"C11", "C22", "C12", "C23", "C44", "C55"}) expect_field(*row, key, m["moduli"][key]);
        for (const char* key : {"B", "B_voigt", "E1", "E2", "nu12", "nu23", "S_P", "S_P_reuss", "ti_deviation"})
          expect_field(*row, key, m[key]);
        for (const char* key : {"VP1", "VP2", "VS1", "VS2"}) expect_field(*row, key, m["velocities"][key]);
        expect_field(*row, "c11_reduced", m["reduced_moduli"]["c11"]);
        expect_field(*row, "c22_reduced", m["reduced_moduli"]["c22"]);
        // The Voigt estimate reduced to TI by the same rule as C.
        Matrix6 voigt;
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) voigt(i, j) = m["C_voigt"][i][j];
        const solvers::TransverseModuli v = solvers::transversely_isotropic(voigt);
        expect_field(*row, "C11_voigt", v.c11);
        expect_field(*row, "C44_voigt", v.c44);
        expect_field(*row, "C11_voigt_over_C11", v.c11 / m["moduli"]["C11"].get<double>());
        const auto& s = infos[k];
        for (const char* key : {"phi", "z", "z_star", "x0", "K0", "c2", "f2", "P", "kappa"}) expect_field(*row, key, s[key]);
        expect_field(*row, "sigma11", s["sigma"][0][0]);
        expect_field(*row, "sigma22", s["sigma"][1][1]);
        // results/ holds the full matrices, to the bit of `granet moduli`'s JSON.
        const StateResults stored = read_state_results(file, k).at("moduli_" + law);
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) EXPECT_EQ(stored.matrices.at("C")(i, j), m["C"][i][j].get<double>());
        EXPECT_EQ(stored.texts.at("law"), law);
        EXPECT_EQ(stored.numbers.at("C11"), m["moduli"]["C11"].get<double>());
      }
    }
  }
}

TEST_F(StudyCli, SamplesTableHoldsWhatTheMeansAreOf) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  const auto rows = read_csv(directory_ + "/study.csv");
  const auto samples = read_csv(directory_ + "/samples.csv");
  ASSERT_EQ(samples.size(), rows.size());  // one sample per state
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(samples[k].at("sample"), "1");
    for (const char* key : {"state", "law", "index", "branch"}) EXPECT_EQ(samples[k].at(key), rows[k].at(key));
    for (const char* key : {"C11", "C44", "B", "phi", "K0"}) EXPECT_EQ(samples[k].at(key), rows[k].at(key)) << key;
  }
}

TEST_F(StudyCli, KilledAndRerunRecomputesNothingStoredAndEndsWithTheSameTable) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  const std::string directory = testing::scratch_path("study-killed");
  std::filesystem::remove_all(directory);
  const CommandResult started =
      run("sh -c '" + granet_command(tiny_study + directory) + " > /dev/null 2>&1 & echo $!'");
  const pid_t pid = std::stoi(started.out);
  // Kill as soon as a state is stored: the study then has states left to make.
  auto stored = [&] {
    std::size_t n = 0;
    for (const std::string state : {"DHi", "LLo"}) {
      const std::string file = directory + "/" + state + "_s1.h5";
      if (std::filesystem::exists(file)) n += count_granet_hdf5_states(file);
    }
    return n;
  };
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(50);
  std::size_t before = 0;
  while ((before = stored()) == 0 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  before = stored();  // what the kill left
  ASSERT_GT(before, 0u);
  ASSERT_LT(before, 2 * states_per_series) << "the study ended before it could be killed";

  const CommandResult rerun = run(granet_command(tiny_study + directory), true);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.out;
  std::ostringstream expected;
  expected << "states: " << before << " found stored, " << 2 * states_per_series - before << " made";
  EXPECT_NE(rerun.out.find(expected.str()), std::string::npos) << rerun.out;
  EXPECT_EQ(read_text(directory + "/study.csv"), read_text(directory_ + "/study.csv"));

  // A third run finds everything and computes nothing.
  const CommandResult again = run(granet_command(tiny_study + directory));
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("states: 6 found stored, 0 made; moduli: 6 states found with their results, 0 computed"),
            std::string::npos)
      << again.out;
}

TEST_F(StudyCli, ANewStudyRecordsTodaysProtocols) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  const auto stored = nlohmann::json::parse(read_text(directory_ + "/study.json"));
  EXPECT_EQ(stored.at("fixed_shear"), false);
  EXPECT_EQ(stored.at("axial_dilation"), false);
  EXPECT_EQ(stored.at("damped_dynamics"), false);
  EXPECT_EQ(stored.at("time_step_fraction"), 0.2);
}

TEST_F(StudyCli, AnotherDescriptionInTheSameDirectoryIsRefused) {
  ASSERT_EQ(result_.exit_code, 0) << result_.out;
  const CommandResult r = run(granet_command("study --no-plots --quiet --n 50 --out " + directory_), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("describes another study"), std::string::npos) << r.out;
}

// --dt-fraction reaches both the preparation and the path: every stored state records it.
TEST(StudyCliTimeStep, TheTimeStepOptionReachesPreparationAndPath) {
  const std::string directory = testing::scratch_path("study-dt");
  std::filesystem::remove_all(directory);
  const CommandResult r = run(granet_command(
      "study --no-plots --quiet --states DHi --n 60 --sigma1 1e4,1e5 --no-unload --laws hertz --preparation-inertia 3e-2 "
      "--path-inertia 3e-2 --stabilization 500 --dt-fraction 0.15 --out " + directory));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string file = directory + "/DHi_s1.h5";
  ASSERT_EQ(count_granet_hdf5_states(file), 2u);
  for (long k = 0; k < 2; ++k)
    EXPECT_EQ(read_granet_hdf5_state(file, k).run_numbers.at("time_step_fraction"), 0.15) << "state " << k;
  EXPECT_EQ(nlohmann::json::parse(read_text(directory + "/study.json")).at("time_step_fraction"), 0.15);
}

// A study.json from before shear-stress control, DLo's dilation along every axis and FIRE's
// frictionless stages lacks the three fields: its states were made with the shear strains held,
// DLo dilated along axis 1 and the frictionless stages by damped dynamics, and the description
// it stands for says so (a rerun would continue it so).
TEST(StudyCliStored, AStoredDescriptionWithoutTheNewerFieldsKeepsTheFormerProtocols) {
  const std::string directory = testing::scratch_path("study-former");
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  std::ofstream(directory + "/study.json") << R"({"states": ["DLo"], "n": 60})";
  const CommandResult r = run(granet_command("study --no-plots --quiet --states DHi --n 60 --out " + directory), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("describes another study"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"fixed_shear\":true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"axial_dilation\":true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"damped_dynamics\":true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"time_step_fraction\":0.1"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace granet
